# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python examples (resources/examples/python) run to the end and write their figures."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(os.environ["RESETLAB_SOURCE_DIR"]) / "resources" / "examples" / "python"


@pytest.mark.parametrize("script,figure", [("paper_table1_fig12.py", "fig12_sensitivity.png"),
                                           ("gamma_sweep.py", "gamma_sweep.png")])
def test_example_runs_and_writes_its_figure(script, figure, tmp_path):
    done = subprocess.run([sys.executable, str(EXAMPLES / script), str(tmp_path)], capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr
    assert f"wrote {tmp_path / figure}" in done.stdout
    assert (tmp_path / figure).stat().st_size > 10_000
