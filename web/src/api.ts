// The API as the app uses it: types generated from api/openapi.yaml (src/generated/api.d.ts, rebuilt by
// `npm run build`, so that a contract change breaks this build), and a fetch wrapper that adds the bearer
// token, supports cancellation and turns problem documents into ApiError.
import type { components } from './generated/api';

type S = components['schemas'];
export type ModelDescription = S['ModelDescription'];
export type ModelMuscle = S['ModelMuscle'];
export type ForcesTrial = S['ForcesTrial'];
export type Options = S['Options'];
export type Criterion = S['Criterion'];
export type Quantity = S['Quantity'];
export type FrameStatus = S['ForcesFrames']['status'][number];
export type Frames = S['ForcesFrames'];
export type Warning = S['Warning'];
export type Subject = S['Subject'];

// ---- Parts of the API announced for the coming releases (issue 14's list: events, gait cycle, EMG
// timing, two legs, multipart, CSV/STO, meta, error codes). Declared here until api/openapi.yaml has them;
// each is optional, so the app works with today's server too.
export type Side = 'r' | 'l';
/** Gait events (s) by key: `heel_strike`, `toe_off`, or for two legs the same with `_r`/`_l` (EventKey). */
export type EventKey = 'heel_strike' | 'toe_off' | 'heel_strike_r' | 'toe_off_r' | 'heel_strike_l' | 'toe_off_l';
export type GaitEvents = Record<string, number[]>;
/** The predicted timing against normative EMG (the spec's EmgTiming, with its phases and muscles). */
export type EmgTiming = S['EmgTiming'];
export type EmgPhase = EmgTiming['phases'][number];
export type EmgMuscle = EmgTiming['muscles'][string];
type PerSide<T> = T | Partial<Record<Side, T>>;
/** A response of POST /forces: today's contract plus the coming, optional parts. */
export type ForcesResponse = Omit<S['ForcesResponse'], 'frames'> & {
  frames: PerSide<Frames>;
  sides?: Side[];
  gait_cycle_percent?: PerSide<number[]>;
  emg_timing?: PerSide<EmgTiming>;
  meta?: Record<string, unknown>;
};
/** A problem's item: today's pointer and message, plus the coming code, and part/line/column of a file. */
export type ProblemItem = S['ProblemItem'] & { code?: string; part?: string; line?: number; column?: number };
export type Problem = Omit<S['Problem'], 'errors'> & { errors: ProblemItem[] };
/** A JSON trial as a file may hold it: the request body, perhaps with events. */
export type TrialDocument = ForcesTrial & { events?: GaitEvents; subject?: Subject };
/** The keys of a multipart request's `options` part. */
export interface OptionsPart {
  options?: Options;
  outputs?: Quantity[];
  events?: GaitEvents;
  subject?: Subject;
}

// ---- The client

let token = ''; // the bearer token: page memory only (never stored)
export function setToken(t: string): void {
  token = t.trim();
}

export class ApiError extends Error {
  constructor(
    readonly status: number,
    readonly problem: Problem,
  ) {
    super(problem.detail ?? problem.title);
  }
}

function headers(extra: Record<string, string> = {}): Headers {
  const h = new Headers(extra);
  if (token) h.set('Authorization', `Bearer ${token}`);
  return h;
}

async function problemOf(res: Response): Promise<Problem> {
  const type = res.headers.get('Content-Type') ?? '';
  const text = await res.text();
  if (type.includes('json')) {
    try {
      const p = JSON.parse(text) as Partial<Problem>;
      return { type: 'about:blank', title: p.title ?? res.statusText, status: p.status ?? res.status, detail: p.detail, errors: p.errors ?? [] };
    } catch {
      // not JSON after all: fall through
    }
  }
  return { type: 'about:blank', title: res.statusText || `HTTP ${res.status}`, status: res.status, detail: text.slice(0, 300) || undefined, errors: [] };
}

async function checked(res: Response): Promise<Response> {
  if (res.ok) return res;
  throw new ApiError(res.status, await problemOf(res));
}

/** A GET answered as text (the bundled trial: kept as text, as a loaded file is). */
export async function getText(path: string, signal?: AbortSignal): Promise<string> {
  const res = await checked(await fetch(path, { headers: headers({ Accept: 'application/json' }), signal }));
  return res.text();
}

export async function getJson<T>(path: string, signal?: AbortSignal): Promise<T> {
  const res = await checked(await fetch(path, { headers: headers({ Accept: 'application/json' }), signal }));
  return (await res.json()) as T;
}

/** What a compute request sends: a JSON body (as text, so that a malformed file reaches the server as it is) or a form. */
export type Body = { kind: 'json'; text: string } | { kind: 'form'; form: FormData };

function init(body: Body, accept: string, signal?: AbortSignal): RequestInit {
  const h = headers({ Accept: accept });
  if (body.kind === 'json') h.set('Content-Type', 'application/json');
  return { method: 'POST', headers: h, body: body.kind === 'json' ? body.text : body.form, signal };
}

export async function postForces(body: Body, signal?: AbortSignal): Promise<ForcesResponse> {
  const res = await checked(await fetch('/forces', init(body, 'application/json', signal)));
  return (await res.json()) as ForcesResponse;
}

export const TABLE_TYPES = { csv: 'text/csv', sto: 'text/x-opensim-storage' } as const;

/** One quantity as a table (rows: time, columns: muscles), by the API's content negotiation. */
export async function postForcesTable(body: Body, format: keyof typeof TABLE_TYPES, quantity: Quantity, signal?: AbortSignal): Promise<Blob> {
  const want = TABLE_TYPES[format];
  const res = await checked(await fetch(`/forces?quantity=${encodeURIComponent(quantity)}`, init(body, want, signal)));
  const got = (res.headers.get('Content-Type') ?? '').split(';')[0]!.trim();
  if (got !== want) {
    throw new ApiError(res.status, {
      type: 'about:blank',
      title: 'Not a table',
      status: res.status,
      detail: `asked for ${want}, the server answered ${got || 'without a Content-Type'}: this server does not offer tables yet`,
      errors: [],
    });
  }
  return res.blob();
}
