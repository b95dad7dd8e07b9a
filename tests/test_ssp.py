"""The coupled system exported as SSP (`cosim ssp`) runs in fmpy's SSP simulation and agrees
with cosim's Jacobi run of the same scenario (fmpy's SSP master is a Jacobi loop)."""
import os
import subprocess

import numpy as np
from fmpy.ssp.simulation import simulate_ssp
from fmpy.util import read_csv

from conftest import ROOT

COSIM = os.path.join(ROOT, "target", "release", "cosim")


def test_ssp_runs_in_fmpy_like_cosim_jacobi(tmp_path, motor_fmu, car_fmu):
    conns = ", ".join(f'"motor{k}.T_e -> car.T_m{k}", "car.omega_m{k} -> motor{k}.omega_m"' for k in range(1, 5))
    inst = "".join(f'[[instances]]\nname = "motor{k}"\nfmu = "motor"\n' for k in range(1, 5))
    stop, h = 0.3, 1e-4
    s = tmp_path / "s.toml"
    s.write_text(f"""connections = [{conns}]
[fmus]
motor = "{motor_fmu}"
car = "{car_fmu}"
{inst}[[instances]]
name = "car"
fmu = "car"
[simulation]
step = {h}
algorithm = "jacobi"
stop_time = {stop}
[[record]]
file = "r.csv"
interval = {h}
variables = ["car.omega_m1", "motor1.T_e"]
""")
    subprocess.run([COSIM, "simulate", str(s), "--output-dir", str(tmp_path)], check=True, capture_output=True)
    ssp = tmp_path / "system.ssp"
    subprocess.run([COSIM, "ssp", str(s), str(ssp)], check=True, capture_output=True)
    ours = read_csv(str(tmp_path / "r.csv"))
    theirs = simulate_ssp(str(ssp), stop_time=stop, step_size=h)
    n = min(len(theirs), len(ours) - 1)
    assert n > 0.9 * stop / h
    # fmpy's row k holds the values after the step from k*h; ours are stamped k*h after k steps.
    for name in ["car.omega_m1", "motor1.T_e"]:
        a, b = ours[name][1:n + 1], theirs[name][:n]
        assert np.allclose(a, b, rtol=1e-6, atol=1e-6 * np.abs(a).max()), name
    assert ours["car.omega_m1"][-1] > 1.0
