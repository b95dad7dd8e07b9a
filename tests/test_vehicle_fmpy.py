"""MotorCar.fmu driven by fmpy: validate, simulate_fmu with the four torque inputs, state
save/restore through FMU2Slave continuing bit-identically."""
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu


def test_validate_reports_no_problems(car_fmu):
    assert validate_fmu(car_fmu) == []


def test_interface_names_units_and_66_dof_docs(car_fmu):
    md = read_model_description(car_fmu)
    v = {x.name: x for x in md.modelVariables}
    for k in range(1, 5):
        assert v[f"T_m{k}"].causality == "input" and v[f"T_m{k}"].unit == "N.m"
        assert v[f"omega_m{k}"].causality == "output" and v[f"omega_m{k}"].unit == "rad/s"
    assert v["v"].unit == "m/s" and v["v"].displayUnit == "km/h"
    assert v["x"].causality == "output"
    for x in md.modelVariables:
        assert x.description, x.name
        if x.causality == "parameter":
            assert any(t in x.description for t in ("[P]", "[S]", "[M]", "[E]")), x.name


def test_simulate_fmu_with_four_torque_inputs(car_fmu):
    md = read_model_description(car_fmu)
    sig = np.zeros(2, dtype=[("time", "f8")] + [(f"T_m{k}", "f8") for k in range(1, 5)])
    sig["time"] = [0.0, 1.0]
    for k in range(1, 5):
        sig[f"T_m{k}"] = 2500.0
    r = simulate_fmu(car_fmu, stop_time=1.0, step_size=1e-4, output_interval=1e-3, input=sig,
                     output=["v", "x", "a_x", "omega_m1", "omega_m4", "N1L", "F_mesh1", "mu_x1"])
    for name in r.dtype.names:
        assert np.all(np.isfinite(r[name])), name
    # Newton with the rotating inertia: about 0.92 m/s² from rest (docs/formulation.md).
    assert abs(r["v"][-1] / 1.0 - 0.921) < 0.01
    i, r0 = 69 / 29, 0.43
    assert abs(r["omega_m1"][-1] / (r["v"][-1] * i / r0) - 1) < 5e-3
    assert np.allclose(r["omega_m1"], r["omega_m4"], rtol=1e-3, atol=1e-2)
    # 2500 N·m through the gear: F_bt = T i / r_b2 ... on the pinion F = T / r_b1.
    assert abs(r["F_mesh1"][-1] - 2500 / 0.100723) < 0.05 * 2500 / 0.100723
    assert 0.08 < r["mu_x1"][-1] < 0.12
    assert md.coSimulation.canSerializeFMUstate


def test_state_restore_and_serialize_bit_identical(car_fmu):
    md = read_model_description(car_fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(car_fmu)
    try:
        def slave(name):
            s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="MotorCar", instanceName=name)
            s.instantiate()
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            s.setReal([vr["v0"]], [20.0])
            s.exitInitializationMode()
            s.setReal([vr[f"T_m{k}"] for k in range(1, 5)], [1200.0] * 4)
            return s

        outs = [vr[n] for n in ("v", "omega_m1", "F_mesh1", "N2R", "a_z", "theta_gb3")]

        def run(s, t0, n):
            res = []
            for k in range(n):
                s.doStep(currentCommunicationPoint=t0 + k * 1e-4, communicationStepSize=1e-4)
                res.append(s.getReal(outs))
            return np.array(res)

        a = slave("a")
        run(a, 0.0, 100)
        st = a.getFMUstate()
        first = run(a, 0.01, 200)
        a.setFMUstate(st)
        assert np.array_equal(run(a, 0.01, 200), first)
        blob = a.serializeFMUstate(st)
        b = slave("b")
        st2 = b.deSerializeFMUstate(blob)
        b.setFMUstate(st2)
        assert np.array_equal(run(b, 0.01, 200), first)
        for s, x in ((a, st), (b, st2)):
            s.freeFMUstate(x)
            s.terminate()
            s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)


@pytest.mark.parametrize("h", [1e-4, 3.7e-4])
def test_any_communication_step(car_fmu, h):
    r = simulate_fmu(car_fmu, stop_time=0.2, step_size=h, output_interval=h,
                     start_values={"T_m1": 1000.0, "T_m2": 1000.0, "T_m3": 1000.0, "T_m4": 1000.0},
                     output=["v"])
    assert abs(r["time"][-1] - 0.2) < h
    assert 0.0 < r["v"][-1] < 0.1
