#!/usr/bin/env python3
"""An independent decode of an Intel C3D file's analog channels (standard library only), for the fixture
task_c3d_decoded.txt that tests/unit/formats/c3d_test.cpp compares readC3d with.

Written from the C3D.ORG user guide ("The C3D File Format"), not from lemmm's reader: the header's first
byte points to the parameter section; groups (negative ID) and parameters (positive ID) are chained by a
byte offset counted from the offset word; the data section starts at block POINT:DATA_START and holds, per
frame, POINT:USED points of 4 words then ANALOG:RATE / POINT:RATE samples of ANALOG:USED channels; words
are 32-bit floats when POINT:SCALE < 0. Physical value = (raw - offset) * scale * gen_scale, in doubles.

Usage: decode_c3d.py FILE > task_c3d_decoded.txt, or decode_c3d.py --check FILE (exit status 1 if the
committed task_c3d_decoded.txt is not what it writes).
"""
import io
import os
import struct
import sys


def parameters(data):
    start = (data[0] - 1) * 512
    if data[start + 3] != 84:
        raise SystemExit("only Intel (84) files are decoded here")
    groups, params = {}, []
    at = start + 4
    while True:
        n = abs(struct.unpack_from("b", data, at)[0])
        gid = struct.unpack_from("b", data, at + 1)[0]
        if n == 0:
            break
        name = data[at + 2 : at + 2 + n].decode("ascii")
        off_at = at + 2 + n
        (offset,) = struct.unpack_from("<h", data, off_at)
        if gid < 0:
            groups[-gid] = name
        else:
            p = off_at + 2
            kind = struct.unpack_from("b", data, p)[0]
            ndim = data[p + 1]
            dims = list(data[p + 2 : p + 2 + ndim])
            p += 2 + ndim
            count = 1
            for d in dims:
                count *= d
            if kind == -1:
                raw = data[p : p + count].decode("latin-1")
                if ndim <= 1:
                    value = [raw.strip(" \0")]
                elif dims[0] == 0:
                    value = []
                else:
                    value = [raw[i : i + dims[0]].strip(" \0") for i in range(0, count, dims[0])]
            else:
                fmt = {1: "B", 2: "h", 4: "f"}[kind]
                value = list(struct.unpack_from("<%d%s" % (count, fmt), data, p))
            params.append((gid, name, value))
        if offset == 0:
            break
        at = off_at + offset
    return {(groups[g], name): v for g, name, v in params if g in groups}


def main(path):
    data = open(path, "rb").read()
    prm = parameters(data)
    point_rate = prm[("POINT", "RATE")][0]
    analog_rate = prm[("ANALOG", "RATE")][0]
    points = prm[("POINT", "USED")][0]
    frames = prm[("POINT", "FRAMES")][0]
    channels = prm[("ANALOG", "USED")][0]
    floats = prm[("POINT", "SCALE")][0] < 0
    assert floats, "the fixture is for a float file"
    spf = int(round(analog_rate / point_rate))
    labels = prm[("ANALOG", "LABELS")]
    units = prm[("ANALOG", "UNITS")]
    scale = prm[("ANALOG", "SCALE")]
    offset = prm[("ANALOG", "OFFSET")]
    gen = prm[("ANALOG", "GEN_SCALE")][0]
    first = struct.unpack_from("<H", data, 6)[0]
    start = (prm[("POINT", "DATA_START")][0] - 1) * 512
    frame_words = 4 * points + spf * channels
    print("rate %r %r" % (point_rate, analog_rate))
    print("frames %d %d" % (first, frames))
    for c in range(channels):
        print("label %d %s" % (c, labels[c]))
        print("unit %d %s" % (c, units[c]))
    # Every channel at the first and last sample, plus ten samples spread over the record, and all ten
    # samples of frame 200 for the EMG channels (28-37).
    total = frames * spf
    picks = sorted({0, 1, spf - 1, spf, total - 1} | {total * i // 10 for i in range(10)})
    for c in range(channels):
        ks = picks + (list(range(200 * spf, 201 * spf)) if c >= 28 else [])
        for k in ks:
            f, s = divmod(k, spf)
            at = start + 4 * (f * frame_words + 4 * points + s * channels + c)
            (raw,) = struct.unpack_from("<f", data, at)
            value = (raw - offset[c]) * scale[c] * gen
            print("sample %d %d %r" % (c, k, value))


if __name__ == "__main__":
    if sys.argv[1] == "--check":
        out, sys.stdout = sys.stdout, io.StringIO()
        main(sys.argv[2])
        written, sys.stdout = sys.stdout.getvalue(), out
        committed = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "task_c3d_decoded.txt")).read()
        print("task_c3d_decoded.txt is " + ("up to date" if written == committed else "NOT what decode_c3d.py writes"))
        sys.exit(0 if written == committed else 1)
    main(sys.argv[1])
