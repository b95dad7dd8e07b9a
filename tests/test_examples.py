"""The example script runs (so the notebook's steps cannot rot) and its numbers make sense."""
import json
import os
import subprocess
import sys

from conftest import ROOT


def test_example_script_runs(tmp_path, motor_fmu, car_fmu):
    script = os.path.join(ROOT, "examples", "coupled_fmpy.py")
    p = subprocess.run([sys.executable, script, "--seconds", "0.5", "--out", str(tmp_path)],
                       capture_output=True, text=True, check=True)
    assert (tmp_path / "coupled_fmpy.png").stat().st_size > 10_000
    accel = float(p.stdout.split("mean acceleration ")[1].split()[0])
    assert 0.8 < accel < 1.0, p.stdout


def test_notebook_is_stripped_and_uses_the_script():
    nb = json.load(open(os.path.join(ROOT, "examples", "coupled_fmpy.ipynb")))
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert all(c["outputs"] == [] and c["execution_count"] is None for c in code)
    assert any("import coupled_fmpy" in "".join(c["source"]) for c in code)
