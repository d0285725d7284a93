"""The notebook-style example runs end to end and draws its figure."""

import os
import subprocess
import sys

from conftest import ROOT


def test_compare_weightings_example(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg", REDUNDANCY_EXAMPLE_OUT=str(tmp_path))
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / "compare_weightings.py")],
                       env=env, capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "W = 0: task RMSE" in r.stdout
    png = tmp_path / "compare_weightings.png"
    assert png.exists() and png.stat().st_size > 20_000
