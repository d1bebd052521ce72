#!/usr/bin/env python3
"""Writes butterworth.json: SciPy's Butterworth designs and zero-lag filtering of fixed signals, the
definition lemmm's filters must equal (core/src/signal.cpp; tests/unit/signal_test.cpp).

    /usr/bin/python3 tests/data/signal/make_butterworth.py     (Debian 12's python3-scipy, 1.10.1)

Each case: sos = scipy.signal.butter(order, cutoff, btype, output="sos", fs=fs), y =
scipy.signal.sosfiltfilt(sos, x) with its default padding. The inputs are seeded (numpy's legacy
RandomState), so the file is the same on every run of the same SciPy.
"""
import json
import os

import numpy as np
import scipy
import scipy.signal as signal

rng = np.random.RandomState(20261221)
t100 = np.arange(300) / 100.0
t2k = np.arange(1000) / 2000.0
cases = [
    # The coordinates before inverse dynamics: OpenSim's 6 Hz at 100 Hz, a knee-like angle with noise (rad).
    ("lowpass_6Hz_100Hz", 4, [6.0], "lowpass", 100.0, 0.6 * np.sin(2 * np.pi * 1.0 * t100) - 0.3 + 0.01 * rng.standard_normal(300)),
    # Raw EMG's band-pass, 20-450 Hz at 2 kHz, with a DC offset (V).
    ("bandpass_20_450Hz_2kHz", 4, [20.0, 450.0], "bandpass", 2000.0, 1e-4 * rng.standard_normal(1000) * (1 + np.sin(2 * np.pi * 2 * t2k)) + 2e-5),
    # The envelope's low-pass, 6 Hz at 2 kHz, of a rectified signal.
    ("lowpass_6Hz_2kHz", 4, [6.0], "lowpass", 2000.0, np.abs(rng.standard_normal(1000))),
    ("highpass_10Hz_1kHz_order2", 2, [10.0], "highpass", 1000.0, rng.standard_normal(400) + 3.0),
    ("lowpass_15Hz_200Hz_order3", 3, [15.0], "lowpass", 200.0, np.cumsum(rng.standard_normal(200))),
]
out = {"scipy": scipy.__version__, "numpy": np.__version__, "cases": []}
for name, order, cutoff, btype, fs, x in cases:
    sos = signal.butter(order, cutoff if len(cutoff) > 1 else cutoff[0], btype, output="sos", fs=fs)
    y = signal.sosfiltfilt(sos, x)
    out["cases"].append({"name": name, "order": order, "cutoff_hz": cutoff, "band": btype, "fs_hz": fs,
                         "sos": sos.tolist(), "x": x.tolist(), "y": y.tolist()})
# Raw EMG into its linear envelope (DESIGN 6c), as a lab would write it in Python (emg_envelope in the file).
fs = 2000.0
raw = 2e-4 * rng.standard_normal(2000) * (0.2 + np.maximum(0.0, np.sin(2 * np.pi * 1.5 * np.arange(2000) / fs))) + 5e-5
band = signal.sosfiltfilt(signal.butter(4, [20.0, 450.0], "bandpass", output="sos", fs=fs), raw - raw.mean())
envelope = signal.sosfiltfilt(signal.butter(4, 6.0, "lowpass", output="sos", fs=fs), np.abs(band))
out["emg_envelope"] = {"fs_hz": fs, "x": raw.tolist(), "y": envelope.tolist()}
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "butterworth.json"), "w") as f:
    json.dump(out, f, separators=(",", ":"))
    f.write("\n")
