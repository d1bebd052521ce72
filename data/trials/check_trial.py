#!/usr/bin/env python3
"""Check data/trials/winter_gait.json (Sellberg's Appendix H gait trial, see PROVENANCE.md).

Stdlib only.  Usage:  /usr/bin/python3 data/trials/check_trial.py [path/to/trial.json]

Structural checks (exit status 1 if any fails):
  * exact key sets at every level, "units" == {"angle": "rad"}, "foot_angles" == "film";
  * 69 values in every series, all finite numbers;
  * time strictly increasing from 0.0 to 0.972.

Reports (printed, never fatal):
  * spike check of every series (isolated values far from their neighbours' average compared with
    the local curvature), with the cross-check the speed/angle blocks allow;
  * angle-vs-speed agreement: central difference of the angles against the printed speed, per frame,
    with the printed times and with the uniform camera interval 1/69.9 s (the one the speeds were
    computed with); max and RMS per coordinate, frames disagreeing by more than 0.1 rad/s;
  * the ankle check before (as printed, plantarflexion positive) and after the sign flip;
  * the exact MTP identity (the MTP speeds are (a[i+1]-a[i-1]) * 69.9/2 of the MTP angles).
"""
import json
import math
import os
import sys

N = 69
COORDS = ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle",
          "ankle_angle", "subtalar_angle", "mtp_angle"]
TORQUES = ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle",
           "ankle_angle", "subtalar_angle"]
TOP = {"time", "units", "foot_angles", "coordinates", "speeds", "torques"}
FPS = 69.9          # Winter's camera rate (thesis Section 5.1)
TOL = 0.1           # rad/s, threshold for listing a frame in the angle-vs-speed report
HEEL_STRIKE_ROW = 28

errors = []


def fail(msg):
    errors.append(msg)
    print("STRUCTURE FAIL: " + msg)


def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def check_structure(doc):
    if not isinstance(doc, dict):
        fail("top level is not an object")
        return
    if set(doc) != TOP:
        fail("top-level keys %s, expected %s" % (sorted(doc), sorted(TOP)))
    if doc.get("units") != {"angle": "rad"}:
        fail('units must be {"angle": "rad"}, got %r' % (doc.get("units"),))
    if doc.get("foot_angles") != "film":
        fail('foot_angles must be "film", got %r' % (doc.get("foot_angles"),))
    series = [("time", doc.get("time"))]
    for group, keys in (("coordinates", COORDS), ("speeds", COORDS), ("torques", TORQUES)):
        g = doc.get(group)
        if not isinstance(g, dict):
            fail("%s is not an object" % group)
            continue
        if set(g) != set(keys):
            fail("%s keys %s, expected %s" % (group, sorted(g), sorted(keys)))
        for k in keys:
            series.append(("%s.%s" % (group, k), g.get(k)))
    for name, s in series:
        if not isinstance(s, list):
            fail("%s is not an array" % name)
            continue
        if len(s) != N:
            fail("%s has %d values, expected %d" % (name, len(s), N))
        bad = [i + 1 for i, x in enumerate(s) if not is_num(x)]
        if bad:
            fail("%s has non-finite or non-numeric values at rows %s" % (name, bad))
    t = doc.get("time")
    if isinstance(t, list) and len(t) == N and all(is_num(x) for x in t):
        if t[0] != 0.0:
            fail("time[0] = %r, expected 0.0" % t[0])
        if abs(t[-1] - 0.972) > 1e-12:
            fail("time[-1] = %r, expected 0.972" % t[-1])
        nonincr = [i + 1 for i in range(N - 1) if not t[i + 1] > t[i]]
        if nonincr:
            fail("time not strictly increasing after rows %s" % nonincr)


# ----------------------------------------------------------------------------------------------
def median(xs):
    xs = sorted(xs)
    n = len(xs)
    if n == 0:
        return 0.0
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def residuals(t, x):
    """r[i] = x[i] minus the linear interpolation of its two neighbours (None at the ends)."""
    r = [None] * len(x)
    for i in range(1, len(x) - 1):
        w = (t[i] - t[i - 1]) / (t[i + 1] - t[i - 1])
        r[i] = x[i] - ((1 - w) * x[i - 1] + w * x[i + 1])
    return r


def spikes(t, x, k=5.0):
    """Isolated spikes: |r[i]| > k * (median |r| over rows i-6..i+6 without i-1, i, i+1) and above
    a floor of 1 % of the series' range.  A misread digit at row i produces a residual at i and
    half of it (with opposite sign) at i-1 and i+1, which is why those are excluded."""
    r = residuals(t, x)
    span = max(x) - min(x)
    floor = max(0.01 * span, 1e-12)
    out = []
    for i in range(1, len(x) - 1):
        ref = [abs(r[j]) for j in range(max(1, i - 6), min(len(x) - 1, i + 7))
               if abs(j - i) > 1 and r[j] is not None]
        scale = median(ref)
        if abs(r[i]) > floor and abs(r[i]) > k * max(scale, floor / k):
            out.append((i, r[i], scale))
    return out


def cdiff(t, x, uniform):
    """Central differences at rows 2..68, one-sided at rows 1 and 69."""
    n = len(x)
    d = [None] * n
    for i in range(n):
        a, b = max(0, i - 1), min(n - 1, i + 1)
        dt = (b - a) / FPS if uniform else t[b] - t[a]
        d[i] = (x[b] - x[a]) / dt
    return d


def agreement(t, ang, spd, uniform):
    d = cdiff(t, ang, uniform)
    diffs = [d[i] - spd[i] for i in range(N)]
    inner = diffs[1:-1]
    mx_i = max(range(1, N - 1), key=lambda i: abs(diffs[i]))
    rms = math.sqrt(sum(e * e for e in inner) / len(inner))
    big = [(i + 1, d[i], spd[i], diffs[i]) for i in range(1, N - 1) if abs(diffs[i]) > TOL]
    ends = [(1, d[0], spd[0], diffs[0]), (N, d[-1], spd[-1], diffs[-1])]
    return abs(diffs[mx_i]), mx_i + 1, rms, big, ends, d


def report(doc):
    t = doc["time"]
    C, S, T = doc["coordinates"], doc["speeds"], doc["torques"]

    print("\n=== Spike check (isolated values vs. neighbours' average, relative to local curvature) ===")
    print("row = 1-based frame; resid = value minus linear interpolation of its neighbours;"
          " scale = median |resid| nearby")
    groups = [("coordinates", COORDS, C), ("speeds", COORDS, S), ("torques", TORQUES, T)]
    for gname, keys, g in groups:
        for k in keys:
            x = g[k]
            name = "%s.%s" % (gname, k)
            if max(x) == min(x):
                print("%-28s constant %r in all 69 rows: nothing to check" % (name, x[0]))
                continue
            sp = spikes(t, x)
            if not sp:
                print("%-28s no isolated spikes" % name)
                continue
            for i, r, sc in sp:
                note = ""
                if gname == "coordinates":
                    d = cdiff(t, x, True)
                    nb = [j for j in (i - 1, i + 1) if 0 < j < N - 1]
                    ok = all(abs(d[j] - S[k][j]) <= TOL for j in nb)
                    note = ("speeds at rows %s agree with the printed value -> real, kept" % [j + 1 for j in nb]
                            if ok else "speeds at rows %s DISAGREE -> likely misread" % [j + 1 for j in nb])
                elif gname == "speeds":
                    d = cdiff(t, C[k], True)
                    ok = abs(d[i] - x[i]) <= TOL
                    note = ("angle central difference %.3f confirms it -> real, kept" % d[i] if ok
                            else "angle central difference %.3f CONTRADICTS it -> likely misread" % d[i])
                else:
                    note = "no speed cross-check for torques"
                    if HEEL_STRIKE_ROW <= i + 1 <= HEEL_STRIKE_ROW + 3:
                        note += "; heel-strike transient (heel contact is row 28)"
                print("%-28s row %2d value %10.5f resid %+9.4f scale %8.4f  %s"
                      % (name, i + 1, x[i], r, sc, note))

    print("\n=== Angle vs. speed: central difference of the angles minus the printed speed (rad/s) ===")
    print("Rows 2-68 use central differences; rows 1 and 69 only one-sided ones (listed separately, not in max/RMS).")
    print("'printed t' uses the printed times (rounded to 1 ms, so a 2-frame step is 0.028 or 0.029 s);"
          " 'uniform' uses 2/69.9 s, the interval the speeds were computed with.")
    rows = []
    for k in COORDS:
        ang, spd = C[k], S[k]
        if max(ang) == min(ang) and max(spd) == min(spd):
            print("%-15s angle and speed constant (%r, %r): agree trivially" % (k, ang[0], spd[0]))
            continue
        for uniform in (False, True):
            mx, at, rms, big, ends, _ = agreement(t, ang, spd, uniform)
            label = "uniform  " if uniform else "printed t"
            print("%-15s %s  max %.4g (row %2d)  RMS %.4g  rows >%.1f: %d   ends: row1 %+.3f, row69 %+.3f"
                  % (k, label, mx, at, rms, TOL, len(big), ends[0][3], ends[1][3]))
            for r, dd, v, e in big:
                print("%17s row %2d: central diff %8.3f  speed %8.3f  diff %+7.3f" % ("", r, dd, v, e))
        rows.append(k)

    print("\n--- ankle_angle before the sign flip (film D/P angle and rate as printed, plantarflexion positive) ---")
    ang = [-a for a in C["ankle_angle"]]
    spd = [-v for v in S["ankle_angle"]]
    for uniform in (False, True):
        mx, at, rms, big, ends, _ = agreement(t, ang, spd, uniform)
        print("ankle (printed)  %s  max %.4f (row %2d)  RMS %.4f  rows >%.1f: %d"
              % ("uniform  " if uniform else "printed t", mx, at, rms, TOL, len(big)))
    print("(the flip negates angle and rate together, so the agreement is identical; the evidence for the"
          " flip is physical: row 1 = toe-off prints about +15 deg, late stance about -7 deg)")

    print("\n--- MTP identity: speed == (a[i+1] - a[i-1]) * 69.9 / 2 ---")
    a, v = C["mtp_angle"], S["mtp_angle"]
    res = [(a[i + 1] - a[i - 1]) * FPS / 2 - v[i] for i in range(1, N - 1)]
    worst = max(range(len(res)), key=lambda j: abs(res[j]))
    print("max |residual| %.2e rad/s at row %d (rows 2-68)" % (abs(res[worst]), worst + 2))

    print("\n--- facts the mapping relies on ---")
    aa = C["ankle_angle"]
    print("ankle_angle row 1 (toe-off) %+.1f deg, min %+.1f deg, max (late stance) %+.1f deg at row %d"
          % (math.degrees(aa[0]), math.degrees(min(aa)), math.degrees(max(aa)), aa.index(max(aa)) + 1))
    m = C["mtp_angle"]
    print("mtp_angle max %+.1f deg at row %d (toes extended before toe-off at row 70)"
          % (math.degrees(max(m)), m.index(max(m)) + 1))
    ta = T["ankle_angle"]
    print("ankle torque min %.1f N m at row %d (push-off plantarflexor moment); at heel contact row 28: %.1f"
          % (min(ta), ta.index(min(ta)) + 1, ta[HEEL_STRIKE_ROW - 1]))
    print("hip flexion torque at row 28: %.1f, knee torque at row 28: %.1f (heel-strike transient)"
          % (T["hip_flexion"][HEEL_STRIKE_ROW - 1], T["knee_angle"][HEEL_STRIKE_ROW - 1]))


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "winter_gait.json")
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        print("STRUCTURE FAIL: cannot load %s: %s" % (path, e))
        return 1
    check_structure(doc)
    if errors:
        print("\n%d structural failure(s)" % len(errors))
        return 1
    print("structure OK: %s (6 top-level keys, 7 coordinates, 7 speeds, 6 torques, 69 finite values each,"
          " time 0.0 .. 0.972 strictly increasing)" % path)
    report(doc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
