#!/usr/bin/python3
"""Re-runnable cross-check of data/models/lemmm.json (stdlib only).

    /usr/bin/python3 data/models/check_model.py [--model PATH] [--gait2392 PATH]

1. Structural rules of docs/model-format.md (fields, units, orders, counts, splines, intervals).
2. Muscle parameters against Table 4.4 of the thesis, typed below as a literal table, and against the
   second printing of the same numbers (the Block Data arrays Fmo/Lmo/Lts/Alphao, also typed below).
3. Each muscle's path against the point chain its FORTRAN routine sums for L^MT (typed below).
4. Every path point against the nearest point of the same muscle on the same body in OpenSim gait2392
   (femur<->femur_r, tibia<->tibia_r, calcaneus<->calcn_r, toes<->toes_r; patella skipped), plus joints,
   knee splines and coordinate ranges. Differences are reported, classified as a documented gait2392
   revision or not; they never fail the check (gait2392 only arbitrates OCR-garbled numbers).
5. L^MT at the reference pose (all coordinates 0) computed from the file, as a sanity check.

Exit status 1 on a structural error, a Table 4.4 mismatch or a wrong point chain; 0 otherwise.
"""
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_MODEL = os.path.join(HERE, "lemmm.json")
DEFAULT_GAIT = "/work/shared/reference/gait2392_thelen2003muscle.osim"

# ----------------------------------------------------------------------------------------------
# Table 4.4 (thesis lines 524-573), typed from the text: number, name, F_o^M (N), L_o^M (cm),
# alpha_0 (deg), L_s^T (cm)
TABLE_4_4 = """
1 gluteus medius 1 550.0 5.4 8.0 7.8
2 gluteus medius 2 380.0 8.4 0.0 5.3
3 gluteus medius 3 435.0 6.5 19.0 5.3
4 gluteus minimus 1 180.0 6.8 10.0 1.6
5 gluteus minimus 2 190.0 5.6 0.0 2.6
6 gluteus minimus 3 215.0 3.8 1.0 5.1
7 gluteus maximus 1 380.0 14.2 5.0 12.5
8 gluteus maximus 2 550.0 14.7 0.0 12.7
9 gluteus maximus 3 370.0 14.4 5.0 14.5
10 adductor magnus 1 345.0 8.7 5.0 6.0
11 adductor magnus 2 310.0 12.1 3.0 13.0
12 adductor magnus 3 445.0 13.1 5.0 26.0
13 adductor longus 420.0 13.8 6.0 11.0
14 adductor brevis 285.0 13.3 0.0 2.0
15 pectineus 175.0 13.3 0.0 0.1
16 iliacus 430.0 10.0 7.0 9.0
17 psoas 370.0 10.4 8.0 13.0
18 quadratus femoris 255.0 5.4 0.0 2.4
19 gemelli 110.0 2.4 0.0 3.9
20 piriformis 295.0 2.6 10.0 11.5
21 rectus femoris 780.0 8.4 5.0 34.6
22 semimembranosus 1030.0 8.0 15.0 35.9
23 semitendinosus 330.0 20.1 5.0 26.2
24 biceps femoris (long head) 720.0 10.9 0.0 34.1
25 gracilis 110.0 35.2 3.0 14.0
26 sartorius 105.0 57.9 0.0 4.0
27 tensor fasciae latae 155.0 9.5 3.0 42.5
28 vastus medialis 1295.0 8.9 5.0 12.6
29 vastus intermedius 1235.0 8.7 3.0 13.6
30 vastus lateralis 1870.0 8.4 5.0 15.7
31 biceps femoris (short head) 400.0 17.3 23.0 10.0
32 medial gastrocnemius 1115.0 4.5 17.0 40.8
33 lateral gastrocnemius 490.0 6.4 8.0 38.5
34 soleus 2830.0 3.0 25.0 26.8
35 tibialis posterior 1270.0 3.1 12.0 31.0
36 tibialis anterior 600.0 9.8 5.0 22.3
37 flexor digitorum longus 310.0 3.4 7.0 40.0
38 flexor hallucis longus 320.0 4.3 10.0 38.0
39 peroneus brevis 350.0 5.0 5.0 16.1
40 peroneus longus 755.0 4.9 10.0 34.5
41 peroneus tertius 90.0 7.9 13.0 10.0
42 extensor digitorum longus 340.0 10.2 8.0 34.5
43 extensor hallucis longus 110.0 11.1 6.0 30.5
"""

# Block Data (thesis line 1282), the second, independent printing of the same parameters.
BLOCK_FMO = [550.0, 380.0, 435.0, 180.0, 190.0, 215.0, 380.0, 550.0, 370.0, 345.0, 310.0, 445.0, 420.0, 285.0,
             175.0, 430.0, 370.0, 255.0, 110.0, 295.0, 780.0, 1030.0, 330.0, 720.0, 110.0, 105.0, 155.0, 1295.0,
             1235.0, 1870.0, 400.0, 1115.0, 490.0, 2830.0, 1270.0, 600.0, 310.0, 320.0, 350.0, 755.0, 90.0,
             340.0, 110.0]
BLOCK_LMO = [5.4, 8.4, 6.5, 6.8, 5.6, 3.8, 14.2, 14.7, 14.4, 8.7, 12.1, 13.1, 13.8, 13.3, 13.3, 10.0, 10.4, 5.4,
             2.4, 2.6, 8.4, 8.0, 20.1, 10.9, 35.2, 57.9, 9.5, 8.9, 8.7, 8.4, 17.3, 4.5, 6.4, 3.0, 3.1, 9.8, 3.4,
             4.3, 5.0, 4.9, 7.9, 10.2, 11.1]
BLOCK_LTS = [7.8, 5.3, 5.3, 1.6, 2.6, 5.1, 12.5, 12.7, 14.5, 6.0, 13.0, 26.0, 11.0, 2.0, 0.1, 9.0, 13.0, 2.4,
             3.9, 11.5, 34.6, 35.9, 26.2, 34.1, 14.0, 4.0, 42.5, 12.6, 13.6, 15.7, 10.0, 40.8, 38.5, 26.8, 31.0,
             22.3, 40.0, 38.0, 16.1, 34.5, 10.0, 34.5, 30.5]
BLOCK_ALPHAO = [8.0, 0.0, 19.0, 10.0, 0.0, 1.0, 5.0, 0.0, 5.0, 5.0, 3.0, 5.0, 6.0, 0.0, 0.0, 7.0, 8.0, 0.0, 0.0,
                10.0, 5.0, 15.0, 5.0, 0.0, 3.0, 0.0, 3.0, 5.0, 3.0, 5.0, 23.0, 17.0, 8.0, 25.0, 12.0, 5.0, 7.0,
                10.0, 5.0, 10.0, 13.0, 8.0, 6.0]

# Ids (brief / DESIGN section 6) and FORTRAN routine names, Table 4.4 order.
IDS = ("glut_med1 glut_med2 glut_med3 glut_min1 glut_min2 glut_min3 glut_max1 glut_max2 glut_max3 add_mag1 "
       "add_mag2 add_mag3 add_long add_brev pect iliacus psoas quad_fem gem peri rect_fem semimem semiten "
       "bifemlh grac sar tfl vas_med vas_int vas_lat bifemsh med_gas lat_gas soleus tib_post tib_ant flex_dig "
       "flex_hal per_brev per_long per_tert ext_dig ext_hal").split()
ROUTINES = ("GMed1 GMed2 GMed3 GMin1 GMin2 GMin3 GMax1 GMax2 GMax3 AMag1 AMag2 AMag3 AddLong AddBrev Pect "
            "Iliacus Psoas QuadFem Gem Piri RF Semimem Semiten BiFemLH Gra Sar TFL VasMed VasInt VasLat BiFemSH "
            "MedGas LatGas Sol TibPost TibAnt FlexDig FlexHal PerBrev PerLong PerTert ExtDig ExtHal").split()

# The chain each routine sums for L^MT (variable:body, origin -> insertion), read from Appendix F.
# Conditional points carry their IF interval: (lo, hi, lo_inclusive, hi_inclusive).
P, F, T, PA, C, TO = "pelvis", "femur", "tibia", "patella", "calcaneus", "toes"
SPH = [("Origin", P), ("Insertion", F)]                                   # MArSPH
MPH = [("Origin", P), ("EffOrig", P), ("EffIns", F), ("Insertion", F)]    # MArMPH
SPHK = [("Origin", P), ("Insertion", T)]                                  # BArSPHK
MPKA = [("O", F), ("Wrp", F, (-0.77, 0.10, True, True)), ("Oe", T), ("I", C)]   # BiArMPKA
MPA1 = [("O", T), ("Oe", T), ("H1", C), ("H2", C), ("H3", C), ("Ie", TO), ("I", TO)]   # MArMPA1
MPA2 = [("O", T), ("Oe", T), ("I", C)]                                    # MArMPA2
CHAINS = {
    "GMed1": SPH, "GMed2": SPH, "GMed3": SPH, "GMin1": SPH, "GMin2": SPH, "GMin3": SPH,
    "GMax1": MPH, "GMax2": MPH, "GMax3": MPH, "AMag1": SPH, "AMag2": SPH, "AMag3": SPH,
    "AddLong": SPH, "AddBrev": SPH, "Pect": SPH, "Iliacus": MPH, "Psoas": MPH, "QuadFem": SPH, "Gem": SPH,
    "Piri": [("O", P), ("Oe", P), ("I", F)],
    "RF": [("O", P), ("Wrp", F, (-3.0, -1.46, False, False)), ("I", PA)],
    "Semimem": SPHK, "BiFemLH": SPHK,
    "Semiten": [("O", P), ("Ie2", T), ("Ie1", T), ("I", T)],
    "Gra": [("O", P), ("Ie", T), ("I", T)],
    "Sar": [("O", P), ("Oe", F), ("Ie2", T), ("Ie1", T), ("I", T)],
    "TFL": [("O", P), ("Oe", F), ("Ie", F), ("I", T)],
    # VasMed/VasLat: 1-wrap branch closed [-1.78,-1.21] / [-1.92,-1.21], 2-wrap branch open (-3.0,-1.78) / (-3.0,-1.92)
    "VasMed": [("O", F), ("Oe", F), ("Wrp1", F, (-3.0, -1.21, False, True)), ("Wrp2", F, (-3.0, -1.78, False, False)), ("I", PA)],
    "VasInt": [("O", F), ("Oe", F), ("Wrp", F, (-3.0, -1.42, True, True)), ("I", PA)],
    "VasLat": [("O", F), ("Oe", F), ("Wrp1", F, (-3.0, -1.21, False, True)), ("Wrp2", F, (-3.0, -1.92, False, False)), ("I", PA)],
    "BiFemSH": [("O", F), ("I", T)],
    "MedGas": MPKA, "LatGas": MPKA,
    "Sol": [("O", T), ("I", C)],
    "TibPost": [("O", T), ("Oe", T), ("Ie", C), ("I", C)],
    "TibAnt": MPA2, "PerTert": MPA2,
    "FlexDig": [("O", T), ("Oe", T), ("H1", C), ("H2", C), ("H3", C), ("Ie2", TO), ("Ie1", TO), ("I", TO)],
    "FlexHal": MPA1, "ExtHal": MPA1,
    "PerBrev": [("O", T), ("Oe1", T), ("Oe2", T), ("Ie", C), ("I", C)],
    "PerLong": [("O", T), ("Oe1", T), ("Oe2", T), ("Ie3", C), ("Ie2", C), ("Ie1", C), ("I", C)],
    "ExtDig": [("O", T), ("Oe", T), ("H1", C), ("H2", C), ("Ie", TO), ("I", TO)],
}

# gait2392 revisions of Delp 1990 named in /work/shared/reference/README.md (muscle, thesis variable).
DOCUMENTED_POINT_REVISIONS = {
    ("semimem", "Origin"), ("semimem", "Insertion"), ("semiten", "O"), ("semiten", "Ie2"),
    ("bifemlh", "Origin"), ("bifemlh", "Insertion"), ("grac", "O"), ("grac", "Ie"), ("bifemsh", "I"),
    ("med_gas", "O"), ("med_gas", "Wrp"), ("med_gas", "Oe"), ("med_gas", "I"),
    ("lat_gas", "O"), ("lat_gas", "Wrp"), ("lat_gas", "Oe"), ("lat_gas", "I"),
    ("soleus", "I"), ("add_mag3", "Origin"), ("iliacus", "EffOrig"),
}

BODIES = ["pelvis", "femur", "tibia", "patella", "talus", "calcaneus", "toes"]
COORDS = [("hip_flexion", "theta1"), ("hip_adduction", "theta2"), ("hip_rotation", "theta3"),
          ("knee_angle", "theta4"), ("ankle_angle", "theta6"), ("subtalar_angle", "theta7"),
          ("mtp_angle", "theta8")]
GAIT_BODY = {"pelvis": "pelvis", "femur": "femur_r", "tibia": "tibia_r", "talus": "talus_r",
             "calcaneus": "calcn_r", "toes": "toes_r"}
SPLINES = {"femur_tibia_x": "value_m", "femur_tibia_y": "value_m", "tibia_patella_x": "value_m",
           "tibia_patella_y": "value_m", "tibia_patella_rz": "value_rad"}
CURVES = {"active_force_length": ("x_norm_fiber_length", 17), "passive_force_length": ("x_norm_fiber_length", 13),
          "force_velocity": ("x_norm_shortening_velocity", 18), "tendon_force_strain": ("x_strain", 17)}

errors, warnings = [], []


def err(ptr, msg):
    errors.append(f"{ptr}: {msg}")


def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def vec3(v):
    return isinstance(v, list) and len(v) == 3 and all(is_num(x) for x in v)


def table44():
    rows = []
    for line in TABLE_4_4.strip().splitlines():
        parts = line.split()
        rows.append((int(parts[0]), " ".join(parts[1:-4]), *map(float, parts[-4:])))
    return rows


# ---------------------------------------------------------------------------------------------- 1
def check_structure(m):
    if m.get("format") != "lemmm-model/1":
        err("/format", "must be 'lemmm-model/1'")
    for k in ("name", "description"):
        if not isinstance(m.get(k), str):
            err("/" + k, "missing or not a string")
    if m.get("bodies") != BODIES:
        err("/bodies", f"must be exactly {BODIES}")
    cs = m.get("coordinates")
    if not isinstance(cs, list) or [c.get("id") for c in cs] != [c[0] for c in COORDS]:
        err("/coordinates", "must be the seven coordinates in format order")
    else:
        for i, (c, (cid, th)) in enumerate(zip(cs, COORDS)):
            r = c.get("range_rad")
            if c.get("thesis") != th:
                err(f"/coordinates/{i}/thesis", f"expected {th}")
            if not (isinstance(r, list) and len(r) == 2 and all(is_num(x) for x in r) and r[0] < r[1]):
                err(f"/coordinates/{i}/range_rad", "must be [min, max], finite, min < max")
            if not isinstance(c.get("range_source"), str) or not c.get("range_source"):
                err(f"/coordinates/{i}/range_source", "missing")
    j = m.get("joints", {})
    spec = {
        "hip": {"parent": "pelvis", "child": "femur", "type": "euler_312"},
        "knee": {"parent": "femur", "child": "tibia", "type": "planar_z", "coordinate": "knee_angle"},
        "patella": {"parent": "tibia", "child": "patella", "type": "planar_z_driven", "driver": "knee_angle",
                    "rotation_spline": "tibia_patella_rz"},
        "ankle": {"parent": "tibia", "child": "talus", "type": "euler_axis", "coordinate": "ankle_angle"},
        "subtalar": {"parent": "talus", "child": "calcaneus", "type": "euler_axis", "coordinate": "subtalar_angle"},
        "mtp": {"parent": "calcaneus", "child": "toes", "type": "euler_axis", "coordinate": "mtp_angle"},
    }
    if list(j) != list(spec):
        err("/joints", f"must hold {list(spec)} in this order")
    for name, want in spec.items():
        jj = j.get(name, {})
        for k, v in want.items():
            if jj.get(k) != v:
                err(f"/joints/{name}/{k}", f"expected {v!r}")
        if name == "hip":
            if jj.get("coordinates") != ["hip_flexion", "hip_adduction", "hip_rotation"]:
                err("/joints/hip/coordinates", "wrong")
        if name in ("hip", "ankle", "subtalar", "mtp") and not vec3(jj.get("translation_m")):
            err(f"/joints/{name}/translation_m", "must be 3 finite numbers")
        if name in ("ankle", "subtalar", "mtp"):
            a = jj.get("axis")
            if not vec3(a) or math.hypot(*a) == 0:
                err(f"/joints/{name}/axis", "must be a non-zero 3-vector")
        if name in ("knee", "patella"):
            if not is_num(jj.get("translation_z_m")):
                err(f"/joints/{name}/translation_z_m", "missing")
    if j.get("knee", {}).get("translation_splines") != ["femur_tibia_x", "femur_tibia_y"]:
        err("/joints/knee/translation_splines", "wrong")
    if j.get("patella", {}).get("translation_splines") != ["tibia_patella_x", "tibia_patella_y"]:
        err("/joints/patella/translation_splines", "wrong")
    ks = m.get("knee_splines", {})
    if list(ks) != list(SPLINES):
        err("/knee_splines", f"must hold {list(SPLINES)} in this order")
    for name, ykey in SPLINES.items():
        s = ks.get(name, {})
        check_xy(f"/knee_splines/{name}", s, "knee_angle_rad", ykey)
    fa = m.get("film_angles", {})
    if list(fa) != ["ankle_angle", "subtalar_angle", "mtp_angle"] or not all(is_num(v) for v in fa.values()):
        err("/film_angles", "must be ankle_angle, subtalar_angle, mtp_angle numbers")
    cv = m.get("curves", {})
    if list(cv) != list(CURVES):
        err("/curves", f"must hold {list(CURVES)} in this order")
    for name, (xkey, n) in CURVES.items():
        s = cv.get(name, {})
        check_xy(f"/curves/{name}", s, xkey, "y_norm_force")
        if len(s.get(xkey, [])) != n:
            err(f"/curves/{name}/{xkey}", f"Block Data declares {n} control points")
    mt = m.get("musculotendon", {})
    for k in ("tendon_stiffness_numerator", "max_shortening_velocity_per_s", "slack_fiber_length_norm",
              "overstretch_fiber_length_norm", "tendon_strain_warning"):
        if not is_num(mt.get(k)):
            err(f"/musculotendon/{k}", "missing")
    ms = m.get("muscles")
    if not isinstance(ms, list) or len(ms) != 43:
        err("/muscles", "must be exactly 43 muscles")
        return
    seen = set()
    for i, mu in enumerate(ms):
        ptr = f"/muscles/{i}"
        if mu.get("number") != i + 1:
            err(ptr + "/number", f"expected {i + 1}")
        if mu.get("id") != IDS[i]:
            err(ptr + "/id", f"expected {IDS[i]}")
        if mu.get("id") in seen:
            err(ptr + "/id", "duplicate")
        seen.add(mu.get("id"))
        if mu.get("routine") != ROUTINES[i]:
            err(ptr + "/routine", f"expected {ROUTINES[i]}")
        if not isinstance(mu.get("name"), str):
            err(ptr + "/name", "missing")
        for k in ("max_isometric_force_N", "optimal_fiber_length_m", "tendon_slack_length_m"):
            if not (is_num(mu.get(k)) and mu[k] > 0):
                err(f"{ptr}/{k}", "must be > 0")
        a = mu.get("pennation_angle_deg")
        if not (is_num(a) and 0 <= a < 90):
            err(ptr + "/pennation_angle_deg", "must be in [0, 90)")
        path = mu.get("path")
        if not isinstance(path, list) or len(path) < 2:
            err(ptr + "/path", "needs at least two points")
            continue
        uncond = 0
        for k, p in enumerate(path):
            pp = f"{ptr}/path/{k}"
            if not isinstance(p.get("name"), str):
                err(pp + "/name", "missing")
            if p.get("body") not in BODIES:
                err(pp + "/body", f"unknown body {p.get('body')!r}")
            if not vec3(p.get("location_m")):
                err(pp + "/location_m", "must be 3 finite numbers")
            aw = p.get("active_when")
            if aw is None:
                uncond += 1
            else:
                if aw.get("coordinate") != "knee_angle":
                    err(pp + "/active_when/coordinate", "only knee_angle is allowed")
                lo, hi = aw.get("min_rad"), aw.get("max_rad")
                if not (is_num(lo) and is_num(hi) and lo < hi):
                    err(pp + "/active_when", "needs finite min_rad < max_rad")
                for b in ("min_inclusive", "max_inclusive"):
                    if not isinstance(aw.get(b), bool):
                        err(f"{pp}/active_when/{b}", "must be true/false")
        if uncond < 2:
            err(ptr + "/path", "needs at least two unconditional points")


def check_xy(ptr, s, xkey, ykey):
    x, y = s.get(xkey), s.get(ykey)
    if not (isinstance(x, list) and isinstance(y, list)):
        err(ptr, f"needs {xkey} and {ykey} arrays")
        return
    if len(x) != len(y) or len(x) < 3:
        err(ptr, f"{xkey}/{ykey} must have equal length >= 3 (have {len(x)}, {len(y)})")
    if not all(is_num(v) for v in x + y):
        err(ptr, "non-finite value")
        return
    if any(b <= a for a, b in zip(x, x[1:])):
        err(ptr + "/" + xkey, "knots must be strictly increasing")


# ---------------------------------------------------------------------------------------------- 2
def check_table44(m):
    rows = table44()
    bad = 0
    # the two printings against each other
    for r in rows:
        n = r[0] - 1
        if (r[2], r[3], r[4], r[5]) != (BLOCK_FMO[n], BLOCK_LMO[n], BLOCK_ALPHAO[n], BLOCK_LTS[n]):
            print(f"  SOURCE CONFLICT muscle {r[0]}: Table 4.4 {r[2:]} vs Block Data "
                  f"{(BLOCK_FMO[n], BLOCK_LMO[n], BLOCK_ALPHAO[n], BLOCK_LTS[n])}")
    for r, mu in zip(rows, m.get("muscles", [])):
        num, name, Fo, Lo, al, Ls = r
        got = (mu.get("name"), mu.get("max_isometric_force_N"), mu.get("optimal_fiber_length_m"),
               mu.get("pennation_angle_deg"), mu.get("tendon_slack_length_m"))
        want = (name, Fo, Lo / 100.0, al, Ls / 100.0)
        ok = got[0] == want[0] and all(is_num(g) and abs(g - w) <= 1e-9 for g, w in zip(got[1:], want[1:]))
        if not ok:
            bad += 1
            err(f"/muscles/{num - 1}", f"Table 4.4 mismatch: file {got} vs thesis {want}")
    print(f"  Table 4.4 vs Block Data: {'identical (172 numbers)' if all((r[2], r[3], r[4], r[5]) == (BLOCK_FMO[r[0]-1], BLOCK_LMO[r[0]-1], BLOCK_ALPHAO[r[0]-1], BLOCK_LTS[r[0]-1]) for r in rows) else 'DIFFER (see above)'}")
    print(f"  file vs Table 4.4: {43 - bad} of 43 muscles match (names, F, L_o, alpha_0, L_s; cm -> m)")


# ---------------------------------------------------------------------------------------------- 3
def check_chains(m):
    bad = 0
    for i, mu in enumerate(m.get("muscles", [])):
        want = CHAINS.get(mu.get("routine"))
        path = mu.get("path", [])
        got = []
        for p in path:
            aw = p.get("active_when")
            t = (p.get("fortran"), p.get("body"))
            if aw:
                t = t + ((aw.get("min_rad"), aw.get("max_rad"), aw.get("min_inclusive"), aw.get("max_inclusive")),)
            got.append(t)
        if want is None or got != [tuple(w) for w in want]:
            bad += 1
            err(f"/muscles/{i}/path", f"chain {got} differs from routine {mu.get('routine')}: {want}")
    print(f"  point chains (order, body, FORTRAN variable, IF intervals): {43 - bad} of 43 as in the routines")


# ---------------------------------------------------------------------------------------------- 4
def load_gait(path):
    root = ET.parse(path).getroot()
    muscles = {}
    for mu in root.iter():
        if not mu.tag.endswith("Muscle") or mu.find("GeometryPath") is None:
            continue
        pts = []
        for pp in mu.find("GeometryPath").find("PathPointSet").find("objects"):
            body = pp.find("socket_parent_frame").text.split("/")[-1]
            loc = pp.find("location")
            if loc is None:   # MovingPathPoint (quadriceps on the tibia): no fixed location
                continue
            extra = ""
            if pp.tag == "ConditionalPathPoint":
                extra = f" conditional {pp.find('range').text.split()} on {pp.find('socket_coordinate').text.split('/')[-1]}"
            pts.append((pp.get("name"), body, [float(v) for v in loc.text.split()], extra))
        muscles[mu.get("name")] = {
            "F": float(mu.find("max_isometric_force").text), "Lo": float(mu.find("optimal_fiber_length").text),
            "Ls": float(mu.find("tendon_slack_length").text),
            "alpha": math.degrees(float(mu.find("pennation_angle_at_optimal").text)), "points": pts}
    coords = {}
    for c in root.iter("Coordinate"):
        r = c.find("range")
        if r is not None:
            coords[c.get("name")] = [float(v) for v in r.text.split()]
    joints = {}
    for jn in root.iter("CustomJoint"):
        d = {"splines": [], "axes": [], "offsets": []}
        for f in jn.iter("PhysicalOffsetFrame"):
            d["offsets"].append([float(v) for v in f.find("translation").text.split()])
        for ta in jn.iter("TransformAxis"):
            d["axes"].append((ta.get("name"), [float(v) for v in ta.find("axis").text.split()]))
            sp = ta.find("SimmSpline")
            if sp is not None:
                d["splines"].append((ta.get("name"), [float(v) for v in sp.find("x").text.split()],
                                     [float(v) for v in sp.find("y").text.split()]))
        joints[jn.get("name")] = d
    return muscles, coords, joints


def compare_gait(m, gpath):
    if not os.path.exists(gpath):
        print(f"  gait2392 file {gpath} not found: comparison skipped")
        return
    gm, gc, gj = load_gait(gpath)
    npt = nbig = nundoc = 0
    par = {"F": 0, "Lo": 0, "Ls": 0, "alpha": 0}
    print("  Parameters (thesis kept in every case: Table 4.4 = Block Data, both legible):")
    for mu in m["muscles"]:
        g = gm.get(mu["id"] + "_r")
        if g is None:
            print(f"    {mu['id']}: no gait2392 muscle {mu['id']}_r")
            continue
        d = []
        if abs(g["F"] - mu["max_isometric_force_N"]) > 1e-9:
            par["F"] += 1
            d.append(f"F {mu['max_isometric_force_N']:g} vs {g['F']:g} N (x{g['F'] / mu['max_isometric_force_N']:.2f})")
        if abs(g["Lo"] - mu["optimal_fiber_length_m"]) > 1e-6:
            par["Lo"] += 1
            d.append(f"Lo {mu['optimal_fiber_length_m']:g} vs {g['Lo']:g} m")
        if abs(g["Ls"] - mu["tendon_slack_length_m"]) > 1e-6:
            par["Ls"] += 1
            d.append(f"Ls {mu['tendon_slack_length_m']:g} vs {g['Ls']:g} m")
        if abs(g["alpha"] - mu["pennation_angle_deg"]) > 1e-3:
            par["alpha"] += 1
            d.append(f"alpha {mu['pennation_angle_deg']:g} vs {g['alpha']:.3f} deg")
        if d:
            print(f"    {mu['id']:9s} " + "; ".join(d))
    print(f"    counts: F {par['F']}, L_o {par['Lo']}, L_s {par['Ls']}, alpha_0 {par['alpha']} muscles differ")
    print("  Path points (nearest gait2392 point of the same muscle on the same body; patella skipped):")
    for mu in m["muscles"]:
        g = gm.get(mu["id"] + "_r")
        for p in mu["path"]:
            if p["body"] == "patella":
                continue
            npt += 1
            cands = [(math.dist(p["location_m"], q[2]), q) for q in (g["points"] if g else [])
                     if q[1] == GAIT_BODY[p["body"]]]
            documented = (mu["id"], p.get("fortran")) in DOCUMENTED_POINT_REVISIONS
            tag = "documented gait2392 revision" if documented else "NOT a documented revision: check the OCR"
            if not cands:
                nbig += 1
                nundoc += not documented
                print(f"    {mu['id']:9s} {p.get('fortran', p['name']):9s} {p['body']:9s} {p['location_m']}: "
                      f"gait2392 has no {GAIT_BODY[p['body']]} point [{tag}]")
                continue
            d, q = min(cands, key=lambda t: t[0])
            if d > 1e-4:
                nbig += 1
                nundoc += not documented
                print(f"    {mu['id']:9s} {p.get('fortran', p['name']):9s} {p['body']:9s} {p['location_m']} vs "
                      f"{q[0]} {q[2]}{q[3]}: {d * 1000:.2f} mm [{tag}]")
    print(f"    counts: {npt} points compared, {npt - nbig} within 1e-4 m, {nbig} differ "
          f"({nundoc} not in the documented revision list)")
    if nundoc:
        warnings.append(f"{nundoc} path point(s) differ from gait2392 outside the documented revision groups")
    # gait2392 conditional points that LEMMM does not have, and vice versa
    print("  gait2392 conditional points (LEMMM's own conditions are in the file):")
    for mu in m["muscles"]:
        g = gm.get(mu["id"] + "_r")
        for q in (g["points"] if g else []):
            if q[3]:
                print(f"    {mu['id']:9s} {q[0]} {q[1]} {q[2]}{q[3]}")
    # coordinates
    print("  Coordinate ranges (file vs gait2392):")
    for c in m["coordinates"]:
        r = gc.get(c["id"] + "_r")
        print(f"    {c['id']:15s} {c['range_rad']} vs {r}")
    # joints
    print("  Joints (translations; axes after normalising the printed axis):")
    jmap = {"hip": "hip_r", "ankle": "ankle_r", "subtalar": "subtalar_r", "mtp": "mtp_r"}
    for name, gname in jmap.items():
        jj, gg = m["joints"][name], gj.get(gname)
        if gg is None:
            continue
        off = gg["offsets"][0]
        dt = math.dist(jj["translation_m"], off)
        line = f"    {name:8s} translation {jj['translation_m']} vs {off} ({dt:.1e} m)"
        if "axis" in jj:
            a = jj["axis"]
            n = math.sqrt(sum(v * v for v in a))
            ga = gg["axes"][0][1]
            line += f"; unit axis differs by {math.dist([v / n for v in a], ga):.1e}"
        print(line)
    # knee splines
    print("  Knee femur-tibia splines vs gait2392 knee_r (first knots):")
    sp = {s[0]: s for s in gj.get("knee_r", {"splines": []})["splines"]}
    for mine, gname in (("femur_tibia_x", "translation1"), ("femur_tibia_y", "translation2")):
        s, g = m["knee_splines"][mine], sp.get(gname)
        if g is None:
            continue
        n = len(s["knee_angle_rad"]) - 1
        dx = max(abs(a - b) for a, b in zip(s["knee_angle_rad"][:n], g[1][:n]))
        dy = max(abs(a - b) for a, b in zip(s["value_m"][:n], g[2][:n]))
        print(f"    {mine}: first {n} knots differ by <= {dx:.4f} rad (thesis prints 2 decimals), values by <= {dy:.1e} m; "
              f"thesis last knot ({s['knee_angle_rad'][-1]}, {s['value_m'][-1]}), gait2392 continues "
              f"{list(zip(g[1][n:], g[2][n:]))}")
    knee = next(c for c in m["coordinates"] if c["id"] == "knee_angle")["range_rad"]
    lo = max(s["knee_angle_rad"][0] for s in m["knee_splines"].values())
    hi = min(s["knee_angle_rad"][-1] for s in m["knee_splines"].values())
    # The range is gait2392's; where it passes the knots the end cubics are continued (SPLINT). Bound the
    # extrapolation so that a typo in the range cannot silently stretch it.
    ext = max(lo - knee[0], knee[1] - hi, 0.0)
    print(f"  knee_angle range {knee}; knots common to all five knee splines [{lo}, {hi}]; extrapolated by {ext:.4f} rad")
    if ext > 0.2:
        err("/coordinates/3/range_rad", f"extends more than 0.2 rad beyond the knee spline knots [{lo}, {hi}]")


# ---------------------------------------------------------------------------------------------- 5
def spline(xs, ys):
    n = len(xs)
    y2, u = [0.0] * n, [0.0] * n
    for i in range(1, n - 1):
        sig = (xs[i] - xs[i - 1]) / (xs[i + 1] - xs[i - 1])
        p = sig * y2[i - 1] + 2.0
        y2[i] = (sig - 1.0) / p
        u[i] = (6.0 * ((ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]) - (ys[i] - ys[i - 1]) / (xs[i] - xs[i - 1]))
                / (xs[i + 1] - xs[i - 1]) - sig * u[i - 1]) / p
    for k in range(n - 2, -1, -1):
        y2[k] = y2[k] * y2[k + 1] + u[k]

    def f(x):
        lo, hi = 0, n - 1
        while hi - lo > 1:
            k = (hi + lo) // 2
            if xs[k] > x:
                hi = k
            else:
                lo = k
        h = xs[hi] - xs[lo]
        a, b = (xs[hi] - x) / h, (x - xs[lo]) / h
        return a * ys[lo] + b * ys[hi] + ((a ** 3 - a) * y2[lo] + (b ** 3 - b) * y2[hi]) * h * h / 6.0
    return f


def mm(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mv(A, v):
    return [sum(A[i][k] * v[k] for k in range(3)) for i in range(3)]


def rotz(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]


def euler_axis(axis, t):
    n = math.sqrt(sum(v * v for v in axis))
    e1, e2, e3 = (v / n * math.sin(t / 2) for v in axis)
    e4 = math.cos(t / 2)
    return [[e1 * e1 - e2 * e2 - e3 * e3 + e4 * e4, 2 * (e1 * e2 - e3 * e4), 2 * (e1 * e3 + e2 * e4)],
            [2 * (e1 * e2 + e3 * e4), -e1 * e1 + e2 * e2 - e3 * e3 + e4 * e4, 2 * (e2 * e3 - e1 * e4)],
            [2 * (e1 * e3 - e2 * e4), 2 * (e2 * e3 + e1 * e4), -e1 * e1 - e2 * e2 + e3 * e3 + e4 * e4]]


def shift1(t1, t2, t3):   # Appendix B, Eq. B.17 (3-1-2)
    c1, c2, c3 = math.cos(t1), math.cos(t2), math.cos(t3)
    s1, s2, s3 = math.sin(t1), math.sin(t2), math.sin(t3)
    return [[c1 * c3 - s1 * s2 * s3, -s1 * c2, c1 * s3 + s1 * s2 * c3],
            [s1 * c3 + c1 * s2 * s3, c1 * c2, s1 * s3 - c1 * s2 * c3],
            [-c2 * s3, s2, c2 * c3]]


def frames(m, q):
    """Body frames (R, p) in pelvis coordinates for coordinates q (dict id -> rad)."""
    ks = {k: spline(v["knee_angle_rad"], v.get("value_m", v.get("value_rad"))) for k, v in m["knee_splines"].items()}
    j = m["joints"]
    th4 = q["knee_angle"]
    Rf = shift1(q["hip_flexion"], q["hip_adduction"], q["hip_rotation"])
    pf = j["hip"]["translation_m"]
    Rt = mm(Rf, rotz(th4))
    pt = [a + b for a, b in zip(pf, mv(Rf, [ks["femur_tibia_x"](th4), ks["femur_tibia_y"](th4), j["knee"]["translation_z_m"]]))]
    Rpa = mm(Rt, rotz(ks["tibia_patella_rz"](th4)))
    ppa = [a + b for a, b in zip(pt, mv(Rt, [ks["tibia_patella_x"](th4), ks["tibia_patella_y"](th4), j["patella"]["translation_z_m"]]))]
    Rta = mm(Rt, euler_axis(j["ankle"]["axis"], q["ankle_angle"]))
    pta = [a + b for a, b in zip(pt, mv(Rt, j["ankle"]["translation_m"]))]
    Rc = mm(Rta, euler_axis(j["subtalar"]["axis"], q["subtalar_angle"]))
    pc = [a + b for a, b in zip(pta, mv(Rta, j["subtalar"]["translation_m"]))]
    Rto = mm(Rc, euler_axis(j["mtp"]["axis"], q["mtp_angle"]))
    pto = [a + b for a, b in zip(pc, mv(Rc, j["mtp"]["translation_m"]))]
    I3 = [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]
    return {"pelvis": (I3, [0.0] * 3), "femur": (Rf, pf), "tibia": (Rt, pt), "patella": (Rpa, ppa),
            "talus": (Rta, pta), "calcaneus": (Rc, pc), "toes": (Rto, pto)}


def active(p, q):
    aw = p.get("active_when")
    if not aw:
        return True
    x = q[aw["coordinate"]]
    lo_ok = x >= aw["min_rad"] if aw["min_inclusive"] else x > aw["min_rad"]
    hi_ok = x <= aw["max_rad"] if aw["max_inclusive"] else x < aw["max_rad"]
    return lo_ok and hi_ok


def lmt(m, mu, q, fr=None):
    fr = fr or frames(m, q)
    pts = []
    for p in mu["path"]:
        if active(p, q):
            R, o = fr[p["body"]]
            pts.append([a + b for a, b in zip(o, mv(R, p["location_m"]))])
    return sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))


def lengths(m):
    q0 = {c["id"]: 0.0 for c in m["coordinates"]}
    fr = frames(m, q0)
    print("  L^MT at the reference pose (all coordinates 0) / (L_s^T + L_o^M cos alpha_0):")
    out = []
    for mu in m["muscles"]:
        L = lmt(m, mu, q0, fr)
        ref = mu["tendon_slack_length_m"] + mu["optimal_fiber_length_m"] * math.cos(math.radians(mu["pennation_angle_deg"]))
        out.append(f"{mu['id']} {L:.4f} m ({L / ref:.2f})")
        if not (0.5 < L / ref < 1.6):
            warnings.append(f"{mu['id']}: L^MT/(Ls+Lo cos a0) = {L / ref:.2f} at the reference pose")
    for k in range(0, len(out), 4):
        print("    " + "; ".join(out[k:k + 4]))
    # continuity of L^MT through the knee (conditional points must not make it jump badly)
    print("  Largest L^MT jump over a 0.005 rad knee sweep -2.09..0.0 (wrap points switching on/off):")
    jumps = []
    for mu in m["muscles"]:
        if not any("active_when" in p for p in mu["path"]):
            continue
        prev, worst = None, (0.0, None)
        k = -2.09
        while k <= 0.0 + 1e-12:
            q = dict(q0, knee_angle=k)
            L = lmt(m, mu, q)
            if prev is not None and abs(L - prev) > worst[0]:
                worst = (abs(L - prev), k)
            prev, k = L, round(k + 0.005, 6)
        jumps.append(f"{mu['id']} {worst[0] * 1000:.2f} mm at {worst[1]}")
    print("    " + "; ".join(jumps))


# ----------------------------------------------------------------------------------------------
def main(argv):
    model, gait = DEFAULT_MODEL, DEFAULT_GAIT
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == "--model":
            model = args.pop(0)
        elif a == "--gait2392":
            gait = args.pop(0)
        else:
            print(__doc__)
            return 2
    with open(model) as fh:
        m = json.load(fh)
    print(f"LEMMM model check: {model}")
    print("[1] structure (docs/model-format.md)")
    check_structure(m)
    print(f"  {len(errors)} structural error(s)")
    n_struct = len(errors)
    if n_struct == 0:
        print("[2] parameters vs Table 4.4 / Block Data")
        check_table44(m)
        print("[3] point chains vs the FORTRAN routines")
        check_chains(m)
        print(f"[4] gait2392 cross-check ({gait})")
        compare_gait(m, gait)
        print("[5] kinematic sanity")
        lengths(m)
    print("\nSUMMARY")
    for w in warnings:
        print("  warning: " + w)
    for e in errors:
        print("  ERROR: " + e)
    print(f"  {len(errors)} error(s), {len(warnings)} warning(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
