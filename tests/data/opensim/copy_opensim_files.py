#!/usr/bin/env python3
"""Copy the OpenSim files the ExternalLoads, Storage and model-body tests read into tests/data/opensim/,
from the data beside the repository (../shared: data/trials/opensim_gait10dof18musc_walk/ and
reference/gait2392_thelen2003muscle.osim; see ../shared/data/trials/README.md and
../shared/reference/README.md). Stdlib only, deterministic.
Usage:  /usr/bin/python3 tests/data/opensim/copy_opensim_files.py [--check]

  subject01_walk_grf.xml          byte for byte.
  subject01_walk_grf_30rows.mot   the first 30 data rows of subject01_walk_grf.mot (1501 rows, 223 KB);
                                  the header (its lines end in runs of tabs) is kept byte for byte except
                                  nRows=1501, which becomes nRows=30.
  subject01_bodies.osim           subject01.osim (235 KB) up to and including its </BodySet> line, then
                                  "\t</Model>\n</OpenSimDocument>\n": the Ground and every Body, each line
                                  where the original has it, and nothing of the joints, forces or muscles.
  gait2392_bodies.osim            gait2392_thelen2003muscle.osim (576 KB), cut the same way.

--check compares the committed files with what this script would write (it needs ../shared).
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared"))
TRIAL = os.path.join(SHARED, "data", "trials", "opensim_gait10dof18musc_walk")
ROWS = 30


def read(path):
    with open(path, "rb") as f:
        return f.read()


def grf_rows():
    lines = read(os.path.join(TRIAL, "ExperimentalData", "subject01_walk_grf.mot")).split(b"\n")
    end = lines.index(next(l for l in lines if l.rstrip(b"\t ") == b"endheader"))
    header = [l.replace(b"nRows=1501", b"nRows=%d" % ROWS) if l.startswith(b"nRows=") else l for l in lines[:end + 1]]
    assert any(l.startswith(b"nRows=%d" % ROWS) for l in header)
    return b"\n".join(header + lines[end + 1:end + 2 + ROWS]) + b"\n"


def bodies(path):
    lines = read(path).split(b"\n")
    end = next(i for i, l in enumerate(lines) if l.strip() == b"</BodySet>")
    return b"\n".join(lines[:end + 1]) + b"\n\t</Model>\n</OpenSimDocument>\n"


def outputs():
    return {
        "subject01_walk_grf.xml": read(os.path.join(TRIAL, "ExperimentalData", "subject01_walk_grf.xml")),
        "subject01_walk_grf_30rows.mot": grf_rows(),
        "subject01_bodies.osim": bodies(os.path.join(TRIAL, "subject01.osim")),
        "gait2392_bodies.osim": bodies(os.path.join(SHARED, "reference", "gait2392_thelen2003muscle.osim")),
    }


def main():
    check = "--check" in sys.argv[1:]
    stale = []
    for name, data in outputs().items():
        path = os.path.join(HERE, name)
        if check:
            if not os.path.exists(path) or read(path) != data:
                stale.append(name)
        else:
            with open(path, "wb") as f:
                f.write(data)
    if stale:
        print("not what copy_opensim_files.py writes: " + ", ".join(stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
