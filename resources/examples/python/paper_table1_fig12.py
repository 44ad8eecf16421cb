#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's Table 1 and Fig. 12 from Python: the metrics of PID, Reset PID A and B, and the
sensitivity identified on the sampled loop against the describing function's.

    python3 paper_table1_fig12.py [OUTPUT_FOLDER]
"""
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import resetlab

out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
s = resetlab.study(resetlab.paper_design())

rows = [("phase_margin_deg", "PM [°]"), ("bandwidth_hz", "Bandwidth [Hz]"), ("tracking.rms_nm", "RMS tracking [nm]"),
        ("noise.max_nm", "Max error under noise [nm]"), ("stability.h_beta", "H_β")]
print(f"{'':28s}" + "".join(f"{name:>14s}" for name in s.controllers))
for key, label in rows:
    print(f"{label:28s}" + "".join(f"{str(round(v, 2) if isinstance(v, float) else v):>14s}"
                                   for v in (s.metrics[c][key] for c in s.controllers)))

fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
for ax, name in zip(axes, ["reset_a", "reset_b"]):
    ident = s.identified(name)
    hz = np.geomspace(1.0, 10e3, 400)
    ax.semilogx(hz, 20 * np.log10(np.abs(s.frf(name, "sensitivity", hz=hz))), label="DF |S|")
    ax.semilogx(ident["hz"], 20 * np.log10(np.abs(ident["sensitivity"])), "o", mfc="none", label="identified |S|")
    ax.set_title(f"Fig. 12: {name}")
    ax.set_xlabel("Frequency [Hz]")
    ax.grid(True, which="both", alpha=0.3)
axes[0].set_ylabel("|S| [dB]")
axes[0].legend()
fig.tight_layout()
fig.savefig(out / "fig12_sensitivity.png", dpi=100)
print(f"wrote {out / 'fig12_sensitivity.png'}")
