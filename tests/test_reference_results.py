"""The reference results beside each FMU (FMI cross-check layout: <model>_ref.csv, _ref.opt,
_in.csv, written by scripts/reference_results.py) are what fmpy gets from the FMU as built,
simulated from the .opt and the input file alone.

This is a regression and importer-contract check, not a physics test: the expected values
are an earlier run of these FMUs, published so that other importers can compare with them.
The physics is tested against independent computations elsewhere (fmu-*/tests). A change of
the models' numbers shows up here: rerun the script and say why in the commit."""
import csv
import os

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.util import read_csv

from conftest import ROOT, fmu_path

MODELS = ["TractionMotor", "MotorCar"]


def options(name):
    with open(os.path.join(ROOT, "modelDescription", f"{name}_ref.opt")) as f:
        return {k.strip(): float(v) for k, v in csv.reader(f)}


@pytest.mark.parametrize("name", MODELS)
def test_reference_results_reproduce_from_the_opt_and_input_files(name):
    d = os.path.join(ROOT, "modelDescription")
    opt = options(name)
    ref = read_csv(os.path.join(d, f"{name}_ref.csv"))
    inputs = read_csv(os.path.join(d, f"{name}_in.csv"))
    columns = [n for n in ref.dtype.names if n != "time"]
    assert 1 <= len(columns) <= 10
    r = simulate_fmu(fmu_path(name), start_time=opt["StartTime"], stop_time=opt["StopTime"],
                     step_size=opt["StepSize"], output_interval=opt["OutputInterval"],
                     input=inputs, output=columns)
    assert len(r) == len(ref) and np.array_equal(r["time"], ref["time"])
    for c in columns:
        scale = max(np.abs(ref[c]).max(), 1e-300)
        assert np.allclose(r[c], ref[c], rtol=opt["RelTol"], atol=opt["RelTol"] * scale), c
