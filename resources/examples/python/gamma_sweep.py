#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A sweep of Reset PID A's γ: tracking against precision (the trade-off of the paper's Table 1),
each point a full study of the sampled loop.

    python3 gamma_sweep.py [OUTPUT_FOLDER]
"""
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import resetlab

out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
design = resetlab.paper_design()
gammas, tracking, noise = [], [], []
for gamma in np.linspace(-0.6, 0.6, 13):
    s = resetlab.study(design.with_parameters("reset_a", gamma=float(gamma)), parts=["frequency", "time"],
                       controllers=["reset_a"])
    m = s.metrics["reset_a"]
    if s.errors["reset_a"] or not m["runs_bounded"]:
        print(f"γ = {gamma:+.2f}: {s.errors['reset_a'] or 'a run diverged'}")
        continue
    gammas.append(gamma)
    tracking.append(m["tracking.rms_nm"])
    noise.append(m["noise.rms_nm"])
    print(f"γ = {gamma:+.2f}: PM {m['phase_margin_deg']:.1f}°, tracking {tracking[-1]:.2f} nm RMS, "
          f"noise {noise[-1]:.2f} nm RMS")

fig, ax = plt.subplots(figsize=(6, 4.5))
points = ax.scatter(tracking, noise, c=gammas, cmap="viridis")
fig.colorbar(points, label="γ")
ax.set_xscale("log")  # near γ = 0.6 the phase margin is gone and the error grows by decades
ax.set_xlabel("RMS tracking error [nm]")
ax.set_ylabel("RMS error under noise [nm]")
ax.set_title("Reset PID A: tracking against precision over γ")
ax.grid(True, alpha=0.3)
fig.tight_layout()
fig.savefig(out / "gamma_sweep.png", dpi=100)
print(f"wrote {out / 'gamma_sweep.png'}")
