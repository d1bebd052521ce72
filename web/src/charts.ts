// The per-muscle charts: force (N, left axis) and activation (right axis, 0-1) against % gait cycle (or
// time), one small chart per muscle in function groups, both legs overlaid (left leg dashed). Under each
// chart, Perry's EMG on-intervals and the phases the model predicts the muscle on, with the muscle's
// EMG concordance. Cursors are synchronised across charts.
import uPlot from 'uplot';
import { groupedMuscles } from './groups';
import { LINE, OKABE_ITO } from './palette';
import { axisOf, pick, type Axis, type SideResult } from './results';

const CHART_HEIGHT = 150;
const STRIP_ROW = 8;
const DASH_LEFT = [6, 4];

interface Card {
  id: string;
  figure: HTMLElement;
  plot: uPlot;
  strip: HTMLCanvasElement;
  drawStrip: () => void;
}

export class MuscleCharts {
  private cards: Card[] = [];
  private readonly sync = uPlot.sync('lemmm-muscles');

  constructor(private readonly root: HTMLElement) {}

  destroy(): void {
    for (const c of this.cards) c.plot.destroy();
    this.cards = [];
    this.root.replaceChildren();
  }

  get seriesCount(): number {
    return this.cards.reduce((n, c) => n + c.plot.series.length - 1, 0);
  }

  render(sides: SideResult[]): void {
    this.destroy();
    if (!sides.length) return;
    const axes = sides.map(axisOf);
    const first = sides[0]!;
    const ids = first.muscles.map((m) => m.id);
    const names = new Map(first.muscles.map((m) => [m.id, m.name]));
    const cycle = axes.every((a) => a.cycle);
    const pending: { figure: HTMLElement; make: (width: number) => void }[] = [];
    for (const { group, ids: gids } of groupedMuscles(ids)) {
      const section = el('section', 'group');
      section.dataset.group = group.id;
      const h = el('h4');
      h.textContent = group.name;
      section.append(h);
      const grid = el('div', 'chart-grid');
      section.append(grid);
      this.root.append(section);
      for (const id of gids) {
        const c = this.card(id, names.get(id) ?? id, sides, axes, cycle);
        grid.append(c.figure);
        pending.push(c);
      }
    }
    // Every card of the grid has the same width: measured once, so that layout is computed once.
    const width = Math.max(200, Math.floor((pending[0]?.figure.clientWidth ?? 300) - 2));
    for (const c of pending) c.make(width);
    for (const c of this.cards) c.drawStrip();
  }

  private card(id: string, name: string, sides: SideResult[], axes: Axis[], cycle: boolean): { figure: HTMLElement; make: (width: number) => void } {
    const figure = el('figure', 'muscle');
    figure.dataset.muscle = id;
    const cap = el('figcaption');
    const title = el('span', 'name');
    title.textContent = name;
    const idEl = el('code');
    idEl.textContent = id;
    const conc = el('span', 'concordance');
    const emgs = sides.map((s) => s.emg?.muscles[id] ?? null);
    if (sides.some((s) => s.emg)) {
      conc.textContent = emgs.some(Boolean)
        ? 'EMG concordance ' + sides.map((s, i) => (sides.length > 1 ? `${s.side?.toUpperCase()} ` : '') + (emgs[i] ? `${emgs[i]!.concordance_percent.toFixed(1)} %` : '–')).join(' · ')
        : 'no Perry EMG data';
    }
    cap.append(title, ' ', idEl, conc);
    const plotBox = el('div', 'plot');
    const strip = document.createElement('canvas');
    strip.className = 'emg-strip';
    strip.setAttribute('aria-hidden', 'true');
    figure.append(cap, plotBox, strip);

    // One table for all sides: uPlot.join aligns the sides' x values (nulls where a side has no frame).
    const tables: uPlot.AlignedData[] = sides.map((s, i) => {
      const m = s.muscles.find((x) => x.id === id)!;
      const a = axes[i]!;
      return [a.x, pick(m.force, a.order), pick(m.activation, a.order)];
    });
    const data = tables.length === 1 ? tables[0]! : uPlot.join(tables);
    const series: uPlot.Series[] = [{ label: axes[0]!.label }];
    sides.forEach((s, i) => {
      const dash = i > 0 ? DASH_LEFT : undefined;
      const suffix = sides.length > 1 ? ` (${s.label.toLowerCase()})` : '';
      series.push({ label: `force${suffix}`, scale: 'N', stroke: LINE.force, width: 1.5, dash, spanGaps: true, points: { show: false } });
      series.push({ label: `activation${suffix}`, scale: 'act', stroke: LINE.activation, width: 1.5, dash, spanGaps: true, points: { show: false } });
    });
    figure.dataset.series = String(series.length - 1);
    const make = (width: number) => {
      const opts: uPlot.Options = {
        width,
        height: CHART_HEIGHT,
        series,
        legend: { show: false },
        cursor: { sync: { key: this.sync.key }, drag: { x: false, y: false }, points: { size: 5 } },
        scales: { x: { time: false, ...(cycle ? { range: [0, 100] as uPlot.Range.MinMax } : {}) }, N: { range: (_u, _lo, hi) => [0, niceMax(hi)] }, act: { range: [0, 1] } },
        axes: [
          { size: 28, font: '11px system-ui, sans-serif', ticks: { size: 3 }, ...(cycle ? { splits: () => [0, 20, 40, 60, 80, 100] } : {}) },
          { scale: 'N', size: 46, font: '11px system-ui, sans-serif', ticks: { size: 3 }, values: (_u, v) => v.map(shortN) },
          { scale: 'act', side: 1, size: 30, font: '11px system-ui, sans-serif', ticks: { size: 3 }, grid: { show: false }, values: (_u, v) => v.map((x) => x.toFixed(1)) },
        ],
      };
      const plot = new uPlot(opts, data, plotBox);
      plot.root.setAttribute('role', 'img');
      const peak = sides.map((s) => Math.max(0, ...(s.muscles.find((x) => x.id === id)?.force ?? [0]).filter(Number.isFinite)));
      plot.root.setAttribute('aria-label', `${name}: force (blue, newton, left axis) and activation (orange-red, right axis) against ${axes[0]!.label}; peak force ${peak.map((p) => p.toFixed(0)).join(' and ')} N`);
      const drawStrip = () => drawEmgStrip(strip, plot, sides, id, cycle);
      this.cards.push({ id, figure, plot, strip, drawStrip });
    };
    return { figure, make };
  }

  /** Fits every chart to its card's width. */
  resize(): void {
    for (const c of this.cards) {
      const w = Math.max(200, Math.floor(c.figure.clientWidth - 2));
      if (w !== c.plot.width) c.plot.setSize({ width: w, height: CHART_HEIGHT });
      c.drawStrip();
    }
  }

  /** The charts drawn on one canvas (a PNG download): a grid of cards with their captions. */
  composite(): HTMLCanvasElement {
    const dpr = window.devicePixelRatio || 1;
    const cols = 4;
    const cw = 320;
    const capH = 20;
    const stripH = 2 * STRIP_ROW + 6;
    const ch = capH + CHART_HEIGHT + stripH + 12;
    const rows = Math.ceil(this.cards.length / cols);
    const out = document.createElement('canvas');
    out.width = Math.round((cols * cw + 20) * dpr);
    out.height = Math.round((rows * ch + 50) * dpr);
    const g = out.getContext('2d')!;
    g.scale(dpr, dpr);
    g.fillStyle = '#fff';
    g.fillRect(0, 0, out.width, out.height);
    g.fillStyle = '#000';
    g.font = '600 14px system-ui, sans-serif';
    g.fillText('lemmm: muscle force (blue, N) and activation (orange-red, 0-1); bars: Perry EMG on (grey), model on (blue)', 10, 22);
    this.cards.forEach((c, i) => {
      const x = 10 + (i % cols) * cw;
      const y = 40 + Math.floor(i / cols) * ch;
      g.fillStyle = '#000';
      g.font = '12px system-ui, sans-serif';
      g.fillText(c.figure.querySelector('figcaption')?.textContent ?? c.id, x, y + 14, cw - 10);
      const src = c.plot.ctx.canvas;
      const w = Math.min(cw - 10, src.width / dpr);
      g.drawImage(src, x, y + capH, w, (src.height / dpr) * (w / (src.width / dpr)));
      if (c.strip.width && c.strip.height) g.drawImage(c.strip, x, y + capH + CHART_HEIGHT + 4, w, (c.strip.height / dpr) * (w / (c.strip.width / dpr)));
    });
    return out;
  }
}

function drawEmgStrip(canvas: HTMLCanvasElement, u: uPlot, sides: SideResult[], id: string, cycle: boolean): void {
  const emg = sides.map((s) => s.emg?.muscles[id] ?? null);
  const rows = emg.some(Boolean) ? 1 + sides.length : 0;
  const dpr = window.devicePixelRatio || 1;
  const cssW = u.width;
  const cssH = rows ? rows * STRIP_ROW + (rows - 1) * 2 + 2 : 0;
  canvas.style.width = `${cssW}px`;
  canvas.style.height = `${cssH}px`;
  canvas.width = Math.round(cssW * dpr);
  canvas.height = Math.round(cssH * dpr);
  canvas.dataset.rows = String(rows);
  if (!rows) return;
  const g = canvas.getContext('2d')!;
  g.scale(dpr, dpr);
  const left = u.bbox.left / dpr;
  const width = u.bbox.width / dpr;
  const xmin = u.scales.x?.min ?? 0;
  const xmax = u.scales.x?.max ?? 100;
  const px = (v: number) => left + ((v - xmin) / (xmax - xmin || 1)) * width;
  const bar = (row: number, a: number, b: number, colour: string) => {
    // Intervals are in % of a cycle: repeated over every cycle the axis shows when it shows several.
    const k0 = cycle ? 0 : Math.floor(xmin / 100) - 1;
    const k1 = cycle ? 0 : Math.ceil(xmax / 100) + 1;
    for (let k = k0; k <= k1; ++k) {
      const x0 = Math.max(left, px(a + 100 * k));
      const x1 = Math.min(left + width, px(b + 100 * k));
      if (x1 > x0) {
        g.fillStyle = colour;
        g.fillRect(x0, row * (STRIP_ROW + 2), x1 - x0, STRIP_ROW);
      }
    }
  };
  g.font = '8px system-ui, sans-serif';
  g.textAlign = 'right';
  g.textBaseline = 'middle';
  g.fillStyle = '#333';
  g.fillText('EMG', left - 4, STRIP_ROW / 2);
  g.fillStyle = '#eee';
  g.fillRect(left, 0, width, STRIP_ROW);
  const perry = emg.find(Boolean);
  for (const [a = 0, b = 0] of perry?.on_intervals_percent ?? []) bar(0, a, b, '#555');
  sides.forEach((s, i) => {
    const row = 1 + i;
    g.fillStyle = '#333';
    g.fillText(sides.length > 1 ? `model ${s.side?.toUpperCase()}` : 'model', left - 4, row * (STRIP_ROW + 2) + STRIP_ROW / 2);
    g.fillStyle = '#eee';
    g.fillRect(left, row * (STRIP_ROW + 2), width, STRIP_ROW);
    const m = emg[i];
    if (!m || !s.emg) return;
    for (const ph of s.emg.phases) {
      const cell = m.phases[ph.id]; // a phase without frames is {skipped: true}
      if (cell && 'predicted' in cell && cell.predicted) bar(row, ph.start_percent, ph.end_percent, i ? OKABE_ITO.skyBlue : OKABE_ITO.blue);
    }
  });
}

function niceMax(hi: number | null): number {
  if (!hi || !Number.isFinite(hi) || hi <= 0) return 1;
  const p = Math.pow(10, Math.floor(Math.log10(hi)));
  for (const m of [1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10]) if (m * p >= hi) return m * p;
  return 10 * p;
}

const shortN = (v: number) => (Math.abs(v) >= 1000 ? `${+(v / 1000).toFixed(1)}k` : String(+v.toFixed(Math.abs(v) < 10 ? 1 : 0)));

function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  return e;
}

