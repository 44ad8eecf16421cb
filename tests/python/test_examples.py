# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python examples (resources/examples/python) run to the end and write their figures; the
notebook runs headless, and fails when one of its cells fails."""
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


def test_the_notebook_runs_headless(tmp_path):
    env = dict(os.environ, RESETLAB_EXAMPLES=str(EXAMPLES.parent))
    done = subprocess.run(["jupyter-nbconvert", "--to", "notebook", "--execute", "--output-dir", str(tmp_path),
                           str(EXAMPLES / "measured_stage_to_c.ipynb")], capture_output=True, text=True, env=env,
                          timeout=600)
    assert done.returncode == 0, done.stderr
    executed = (tmp_path / "measured_stage_to_c.ipynb").read_text()
    assert "resetlab_reset_b.c" in executed and "image/png" in executed
