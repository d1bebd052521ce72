#!/usr/bin/env python3
"""Write data/models/gait2392_segments.json: the nominal mass properties of OpenSim's gait2392 leg bodies
(pelvis, femur, tibia, talus, calcn, toes of the right side), the defaults of inverse dynamics when a
request gives no scaled model (DESIGN section 6b). Read from the <Body> elements of
../shared/reference/gait2392_thelen2003muscle.osim (opensim-models, Models/Gait2392_Simbody; CC BY 3.0);
nothing else of that file is used (PROVENANCE.md, "gait2392_segments.json"). Stdlib only, deterministic.
Usage:  /usr/bin/python3 data/models/make_gait2392_segments.py [--check] [path/to/gait2392.osim]

Numbers are the doubles of the file's texts written in Python's shortest round-trip form (repr), so
"11.776999999999999" is written 11.777: the same double. model_mass_kg is the sum of every body's mass in
file order (torso and the left leg included), the mass OpenSim's Scale tool divides the subject's by.
--check compares the committed JSON with what this script would write.
"""
import json
import os
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
DEFAULT_OSIM = os.path.normpath(os.path.join(ROOT, "..", "shared", "reference", "gait2392_thelen2003muscle.osim"))
OUT = os.path.join(HERE, "gait2392_segments.json")
SEGMENTS = [("pelvis", "pelvis"), ("femur", "femur_r"), ("tibia", "tibia_r"), ("talus", "talus_r"), ("calcn", "calcn_r"), ("toes", "toes_r")]


def numbers(body, tag, count):
    e = body.find(tag)
    values = [float(t) for t in e.text.split()]
    assert len(values) == count, (body.get("name"), tag, values)
    return values


def build(path):
    root = ET.parse(path).getroot()
    assert root.tag == "OpenSimDocument" and root.get("Version") == "40000", "expected an OpenSim 4.0 model file"
    bodies = root.find("Model").find("BodySet").find("objects").findall("Body")
    by_name = {b.get("name"): b for b in bodies}
    total = 0.0
    for b in bodies:  # file order, as a C++ sum over readOsimBodies gives it
        total += numbers(b, "mass", 1)[0]
    segments = {}
    for segment, name in SEGMENTS:
        b = by_name[name]
        segments[segment] = {
            "body": name,
            "mass_kg": numbers(b, "mass", 1)[0],
            "mass_center_m": numbers(b, "mass_center", 3),
            "inertia_kg_m2": numbers(b, "inertia", 6),
        }
        if name.endswith("_r"):  # the left body mirrors the right one in z (checked, not assumed)
            l = by_name[name[:-2] + "_l"]
            cr, cl = segments[segment]["mass_center_m"], numbers(l, "mass_center", 3)
            ir, il = segments[segment]["inertia_kg_m2"], numbers(l, "inertia", 6)
            assert numbers(l, "mass", 1)[0] == segments[segment]["mass_kg"], name
            assert cl == [cr[0], cr[1], -cr[2]], name
            assert il == [ir[0], ir[1], ir[2], ir[3], -ir[4], -ir[5]], name
    return {
        "source": "OpenSim gait2392 (opensim-org/opensim-models, Models/Gait2392_Simbody, gait2392_thelen2003muscle.osim; "
                  "lemmm's copy: ../shared/reference/gait2392_thelen2003muscle.osim), the <mass>, <mass_center> and <inertia> of its "
                  "<Body> elements; written by data/models/make_gait2392_segments.py",
        "license": "CC BY 3.0 (the model's <credits>: Delp, Loan, Hoy, Zajac, Topp, Rosen, Thelen, Anderson, Seth)",
        "units": {"mass_kg": "kg", "mass_center_m": "m", "inertia_kg_m2": "kg m^2", "model_mass_kg": "kg"},
        "frames": "each body's own frame (gait2392's); mass_center_m is the centre of mass in it; inertia_kg_m2 is "
                  "[Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about the centre of mass, in the body frame, as OpenSim's <inertia> holds it",
        "side": "right (femur_r, tibia_r, talus_r, calcn_r, toes_r); the left bodies (*_l) mirror them in z: the same mass, "
                "mass_center_m with z negated, inertia_kg_m2 with Ixz and Iyz negated (all products of inertia are 0 here)",
        "model_mass_kg": total,
        "segments": segments,
    }


def text(data):
    return json.dumps(data, indent=2) + "\n"


def main():
    args = [a for a in sys.argv[1:] if a != "--check"]
    data = text(build(args[0] if args else DEFAULT_OSIM))
    if "--check" in sys.argv[1:]:
        with open(OUT, encoding="utf-8") as f:
            if f.read() != data:
                print("gait2392_segments.json is not what make_gait2392_segments.py writes")
                return 1
        return 0
    with open(OUT, "w", encoding="utf-8") as f:
        f.write(data)
    return 0


if __name__ == "__main__":
    sys.exit(main())
