"""Reference results of the two FMUs in the FMI cross-check layout, written beside the
model descriptions (modelDescription/<model>_ref.csv, _ref.opt, _in.csv) and copied beside
the FMUs by scripts/build-fmus; tests/test_reference_results.py simulates each FMU with fmpy
from the .opt and _in.csv and compares with _ref.csv.

    .venv/bin/python scripts/reference_results.py      (after scripts/build-fmus)

The cases are each FMU's DefaultExperiment with inputs that exercise it:
- TractionMotor: speed control at its defaults (I_max 600 A) with the rotor speed ramped
  from rest to 100 rad/s by the outside mechanics: magnetising, then torque at the current
  limit, the speed PI and the stator frequency following the rotor.
- MotorCar: the four motor torques stepped to 2500 N.m from rest: the car accelerates, the
  wheel loads, mesh forces and creep settle.
"""

import os

import numpy as np
from fmpy import read_model_description, simulate_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "modelDescription")

CASES = {
    "TractionMotor": {
        "inputs": {"omega_m": [(0.0, 0.0), (0.5, 100.0)]},
        "outputs": ["T_e_avg", "T_ref", "i_s_a", "psi_s", "omega_rotor", "f_s", "P_dc",
                    "i_s_peak", "status"],
        "interval": 1e-3,
    },
    "MotorCar": {
        "inputs": {f"T_m{k}": [(0.0, 2500.0), (2.0, 2500.0)] for k in range(1, 5)},
        "outputs": ["v", "x", "a_x", "omega_m1", "omega_w1", "N1L", "F_mesh1", "k_mesh1",
                    "mu_x1"],
        "interval": 1e-2,
    },
}


def experiment(path):
    de = read_model_description(path).defaultExperiment
    return float(de.startTime), float(de.stopTime), float(de.stepSize)


def input_signal(case):
    names = list(case["inputs"])
    times = sorted({t for points in case["inputs"].values() for t, _ in points})
    sig = np.zeros(len(times), dtype=[("time", "f8")] + [(n, "f8") for n in names])
    sig["time"] = times
    for n in names:
        t, x = zip(*case["inputs"][n])
        sig[n] = np.interp(times, t, x)
    return sig


def simulate(path, case):
    start, stop, step = experiment(path)
    return simulate_fmu(path, start_time=start, stop_time=stop, step_size=step,
                        output_interval=case["interval"], input=input_signal(case),
                        output=case["outputs"])


def write_csv(path, table):
    names = table.dtype.names
    with open(path, "w") as f:
        f.write(",".join(f'"{n}"' if n != "time" else n for n in names) + "\n")
        for row in table:
            f.write(",".join(repr(float(x)) if isinstance(x, float | np.floating) else str(x)
                             for x in row) + "\n")


def main():
    for name, case in CASES.items():
        fmu = os.path.join(ROOT, "target", "fmu", name + ".fmu")
        start, stop, step = experiment(fmu)
        with open(os.path.join(OUT, f"{name}_ref.opt"), "w") as f:
            f.write(f"StartTime, {start!r}\nStopTime, {stop!r}\nStepSize, {step!r}\n"
                    f"RelTol, 1e-06\nOutputInterval, {case['interval']!r}\n")
        write_csv(os.path.join(OUT, f"{name}_in.csv"), input_signal(case))
        write_csv(os.path.join(OUT, f"{name}_ref.csv"), simulate(fmu, case))
        print(f"wrote modelDescription/{name}_ref.csv, _ref.opt, _in.csv")


if __name__ == "__main__":
    main()
