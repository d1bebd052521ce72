#!/usr/bin/python3
"""Regenerates the plots of docs/validation.md from the service's own output.

Starts lemmm-server (default: build/release/server/lemmm-server) on a free port, posts the bundled trial
to POST /forces, and draws the muscle groups of the thesis' Figures 5.4-5.12 against percent of gait cycle
(0 % = right heel strike; toe off marked), one PNG per figure in docs/validation/. It also prints, per
group, the peak and the mean force in five windows of the cycle (the numbers quoted in validation.md).

    /usr/bin/python3 scripts/plot_validation.py [--server PATH]

Needs Debian's python3-matplotlib (scripts/install-deps.sh installs it).
"""
import argparse
import json
import os
import socket
import subprocess
import sys
import time
import urllib.request

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CYCLE_S = 69.0 / 69.9          # one gait cycle: 69 frames at 69.9 frames/s (DESIGN section 7)
HEEL_STRIKE_S = 0.386          # row 28 of Appendix H
TOE_OFF_THESIS_PCT = 61.83

FIGURES = [
    ("5.4", "Gluteus maximus", ["glut_max1", "glut_max2", "glut_max3"]),
    ("5.5", "Gluteus medius", ["glut_med1", "glut_med2", "glut_med3"]),
    ("5.6", "Adductor magnus", ["add_mag1", "add_mag2", "add_mag3"]),
    ("5.7", "Iliacus and psoas", ["iliacus", "psoas"]),
    ("5.8", "Hamstrings", ["semimem", "semiten", "bifemlh"]),
    ("5.9", "Vasti", ["vas_med", "vas_int", "vas_lat"]),
    ("5.10", "Rectus femoris", ["rect_fem"]),
    ("5.11", "Plantarflexors", ["med_gas", "lat_gas", "soleus"]),
    ("5.12", "Dorsiflexors", ["tib_ant", "ext_dig", "ext_hal"]),
]
WINDOWS = [(0, 20), (20, 40), (40, 60), (60, 80), (80, 100)]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def post(port, path, body):
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", data=json.dumps(body).encode(),
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=60) as r:
        return json.load(r)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--server", default=os.path.join(ROOT, "build/release/server/lemmm-server"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs/validation"))
    args = ap.parse_args()
    port = free_port()
    proc = subprocess.Popen([args.server, "--port", str(port), "--threads", "2", "--host", "127.0.0.1"],
                            stderr=subprocess.PIPE)
    try:
        for _ in range(100):
            try:
                urllib.request.urlopen(f"http://127.0.0.1:{port}/healthz", timeout=1)
                break
            except OSError:
                time.sleep(0.1)
        with open(os.path.join(ROOT, "data/trials/winter_gait.json")) as f:
            trial = json.load(f)
        trial["outputs"] = ["force", "activation", "dynamic_force"]
        res = post(port, "/forces", trial)
    finally:
        proc.terminate()
        proc.wait(timeout=10)

    pct = [((t - HEEL_STRIKE_S) % CYCLE_S) / CYCLE_S * 100.0 for t in res["time"]]
    order = sorted(range(len(pct)), key=lambda i: pct[i])
    status = res["frames"]["status"]
    infeasible = [pct[i] for i in range(len(pct)) if status[i] == "infeasible"]
    os.makedirs(args.out, exist_ok=True)
    print(f"{'figure':7} {'group':20} {'peak N':>8} {'at %':>6}  " + "  ".join(f"{a:>2}-{b:<3}%" for a, b in WINDOWS))
    for number, title, ids in FIGURES:
        fig, ax = plt.subplots(figsize=(7.0, 3.2), dpi=110)
        total = [0.0] * len(pct)
        for mid in ids:
            force = res["muscles"][mid]["force"]
            total = [a + b for a, b in zip(total, force)]
            ax.plot([pct[i] for i in order], [force[i] for i in order], marker=".", ms=3, lw=1.3, label=mid)
        ax.axvline(TOE_OFF_THESIS_PCT, color="k", ls="--", lw=0.9)
        ax.text(TOE_OFF_THESIS_PCT + 0.8, ax.get_ylim()[1] * 0.92, "toe off (61.8 %)", fontsize=8)
        for p in infeasible:
            ax.axvspan(p - 0.7, p + 0.7, color="tab:red", alpha=0.08, lw=0)
        ax.set_xlim(0, 100)
        ax.set_xlabel("% gait cycle (0 = right heel strike)")
        ax.set_ylabel("muscle force (N)")
        ax.set_title(f"Fig. {number} counterpart: {title} (lemmm, POST /forces, bundled trial)", fontsize=9)
        ax.legend(fontsize=8, loc="upper left", frameon=False)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        name = f"fig{number.replace('.', '_')}_{title.lower().replace(' ', '_')}.png"
        fig.savefig(os.path.join(args.out, name))
        plt.close(fig)
        peak_i = max(range(len(total)), key=lambda i: total[i])
        means = []
        for a, b in WINDOWS:
            v = [total[i] for i in range(len(total)) if a <= pct[i] < b]
            means.append(sum(v) / len(v))
        print(f"{number:7} {title:20} {total[peak_i]:8.1f} {pct[peak_i]:6.1f}  " + "  ".join(f"{m:8.1f}" for m in means))
    print(f"infeasible frames at % GC: {', '.join(f'{p:.1f}' for p in infeasible)} (shaded in the plots)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
