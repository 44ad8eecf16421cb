#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python module's performance targets, as medians of repeated runs (JSON on stdout):
py_study_frequency_ms, study(design, parts=["frequency"]); py_frf_points_per_s, frf of 10^5
frequencies for one controller. Run from the release build: PYTHONPATH=build/release/python."""
import json
import statistics
import time

import numpy as np

import resetlab


def median_seconds(f, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


design = resetlab.paper_design()
study_s = median_seconds(lambda: resetlab.study(design, parts=["frequency"]), 31)
s = resetlab.study(design, parts=["frequency"])
hz = np.geomspace(1.0, 1e4, 100_000)
frf_s = median_seconds(lambda: s.frf("reset_b", "loop", hz=hz), 9)
print(json.dumps({"py_study_frequency_ms": study_s * 1e3, "py_frf_points_per_s": hz.size / frf_s}))
