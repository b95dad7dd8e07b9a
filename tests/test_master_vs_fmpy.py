"""The Rust master (cosim) against a small Python master on fmpy's FMU2Slave driving the
same two FMUs with the same Gauss-Seidel order and step: the results agree to round-off."""
import subprocess

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.util import read_csv

from conftest import COSIM, coupled_scenario


def slave(path, name):
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s, vr


def python_master(motor, car, stop, h=1e-4):
    motors = [slave(motor, f"motor{k}") for k in range(1, 5)]
    c, cv = slave(car, "car")
    for m, vr in motors:
        m.setReal([vr["omega_ref"]], [153.0])
    out = []
    n = round(stop / h)
    for k in range(n + 1):
        if k % 10 == 0:
            out.append([k * h, c.getReal([cv["v"]])[0],
                        motors[0][0].getReal([motors[0][1]["T_e"]])[0], c.getReal([cv["omega_m1"]])[0]])
        if k == n:
            break
        t = k * h
        omega = c.getReal([cv[f"omega_m{j}"] for j in range(1, 5)])
        torques = []
        for j, (m, vr) in enumerate(motors):
            m.setReal([vr["omega_m"]], [omega[j]])
            m.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            torques.append(m.getReal([vr["T_e"]])[0])
        c.setReal([cv[f"T_m{j}"] for j in range(1, 5)], torques)
        c.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    return np.array(out)


def test_cosim_equals_a_python_master_on_fmpy(tmp_path, motor_fmu, car_fmu):
    stop = 2.0
    p = coupled_scenario(tmp_path / "s.toml", motor_fmu, car_fmu, stop=stop, omega_ref=153.0)
    subprocess.run([COSIM, "simulate", str(p), "--output-dir", str(tmp_path)], check=True, capture_output=True)
    r = read_csv(str(tmp_path / "r.csv"))
    py = python_master(motor_fmu, car_fmu, stop)
    assert len(r) == len(py)
    assert np.allclose(r["time"], py[:, 0], rtol=0, atol=1e-12)
    for k, name in enumerate(["car.v", "motor1.T_e", "car.omega_m1"], start=1):
        assert np.allclose(r[name], py[:, k], rtol=1e-12, atol=1e-9), name
    assert r["car.v"][-1] > 1.5


def test_cosim_reports_bad_input_on_one_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[fmus]\nx = "missing.fmu"\n[[instances]]\nname = "a"\nfmu = "x"\n[simulation]\nstep = 1e-4\nstop_time = 1\n')
    p = subprocess.run([COSIM, "simulate", str(bad), "--output-dir", str(tmp_path)], capture_output=True, text=True)
    assert p.returncode != 0
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and "missing.fmu" in lines[0] and "no such file" in lines[0], p.stderr
