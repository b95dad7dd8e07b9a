"""The FMI 3.0 FMUs (target/fmu/fmi3/) driven by fmpy: validate with 0 problems, simulate_fmu
of each giving the same values as the FMI 2.0 FMU bit for bit (one engine, one model code),
FMU3Slave with FMU states saved, restored and serialized into another instance continuing
bit-identically, and the binaries exporting exactly the 75 functions of the FMI 3.0 headers."""
import os
import re
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from conftest import FMU_DIR, fmu_path

CI = os.environ.get("CI") == "true"
NAMES = ["TractionMotor", "MotorCar"]


def fmu3(name):
    path = os.path.join(FMU_DIR, "fmi3", name + ".fmu")
    if not os.path.exists(path):
        pytest.fail(f"{path} is missing: run scripts/build-fmus first (scripts/test does)")
    return path


@pytest.mark.parametrize("name", NAMES)
def test_fmi3_fmus_validate_with_no_problems(name):
    assert validate_fmu(fmu3(name)) == []
    md = read_model_description(fmu3(name))
    assert md.fmiVersion == "3.0" and md.coSimulation is not None and md.modelExchange is None
    vrs = [v.valueReference for v in md.modelVariables]
    assert len(vrs) == len(set(vrs)), "value references are unique across types"
    time = [v for v in md.modelVariables if v.causality == "independent"]
    assert [(v.name, v.valueReference) for v in time] == [("time", 0)]


# The same stand-alone runs for both versions: the motor in torque control at a fixed speed,
# the car from rest under a torque step.
RUNS = {
    "TractionMotor": dict(stop_time=0.05, step_size=1e-4, output_interval=1e-4,
                          start_values={"control_mode": 1, "omega_m": 100.0, "T_ref_in": 1500.0},
                          output=["T_e", "i_s_a", "psi_s", "omega_rotor", "P_dc"]),
    "MotorCar": dict(stop_time=0.2, step_size=1e-4, output_interval=1e-3,
                     start_values={f"T_m{k}": 1000.0 for k in range(1, 5)},
                     output=["v", "omega_m1", "F_mesh1", "N1L", "E_mech"]),
}


@pytest.mark.parametrize("name", NAMES)
def test_fmi3_archive_layout(name):
    with zipfile.ZipFile(fmu3(name)) as z:
        names = set(z.namelist())
    assert {"modelDescription.xml", "documentation/index.html", "terminalsAndIcons/icon.png",
            "documentation/licenses/license.txt", f"binaries/x86_64-linux/{name}.so"} <= names
    assert not any(n.startswith("binaries/linux64/") for n in names)
    md = read_model_description(fmu3(name))
    time = next(v for v in md.modelVariables if v.name == "time")
    assert time.unit == "s"


@pytest.mark.parametrize("name", NAMES)
def test_fmi3_gives_the_values_of_fmi2_bit_for_bit(name):
    two = simulate_fmu(fmu_path(name), **RUNS[name])
    three = simulate_fmu(fmu3(name), **RUNS[name])
    assert len(two) == len(three)
    for column in RUNS[name]["output"]:
        a, b = two[column], three[column]
        assert np.all(np.isfinite(a)), column
        assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), column


@pytest.fixture(scope="module")
def motor3():
    d = extract(fmu3("TractionMotor"))
    yield d, read_model_description(d)
    shutil.rmtree(d, ignore_errors=True)


def slave(unzipped, md, name):
    s = FMU3Slave(guid=md.guid, unzipDirectory=unzipped,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    s.instantiate()
    return s


def test_fmu3slave_states_restore_and_serialize_bit_identically(motor3):
    unzipped, md = motor3
    vr = {v.name: v.valueReference for v in md.modelVariables}
    a = slave(unzipped, md, "a")
    a.enterInitializationMode(startTime=0.0)
    a.setInt32([vr["control_mode"]], [1])
    a.exitInitializationMode()
    a.setFloat64([vr["omega_m"], vr["T_ref_in"]], [120.0, 2000.0])
    h, t = 1e-4, 0.0
    for _ in range(50):
        event, terminate, early, last = a.doStep(t, h)
        assert (event, terminate, early) == (False, False, False)
        t += h
        assert last == pytest.approx(t)
    state = a.getFMUState()
    blob = a.serializeFMUState(state)

    def run(fmu, t0, n=80):
        out = []
        for k in range(n):
            fmu.doStep(t0 + k * h, h)
            out.append(fmu.getFloat64([vr["T_e"], vr["i_s_a"], 0]))
        return np.array(out)

    first = run(a, t)
    a.setFMUState(state)
    again = run(a, t)
    assert np.array_equal(first.view(np.uint64), again.view(np.uint64))
    assert first[-1][2] == pytest.approx(t + 80 * h), "time is value reference 0"
    b = slave(unzipped, md, "b")
    b.enterInitializationMode(startTime=0.0)
    b.exitInitializationMode()
    restored = b.deserializeFMUState(blob)
    b.setFMUState(restored)
    other = run(b, t)
    assert np.array_equal(first.view(np.uint64), other.view(np.uint64))
    for fmu, st in ((a, state), (b, restored)):
        fmu.freeFMUState(st)
        fmu.terminate()
        fmu.freeInstance()


def test_fmu3slave_refuses_event_mode_and_bad_calls(motor3):
    unzipped, md = motor3
    s = FMU3Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="TractionMotor",
                  instanceName="events")
    with pytest.raises(Exception):
        s.instantiate(eventModeUsed=True)
    s = slave(unzipped, md, "bad")
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    with pytest.raises(Exception):
        s.getFloat64([99999])
    with pytest.raises(Exception):
        s.setFloat64([0], [1.0])  # time cannot be set
    s.terminate()
    s.freeInstance()


def exported_fmi3(path, tool):
    dump = subprocess.run(tool + [path], check=True, capture_output=True, text=True).stdout
    return set(re.findall(r"fmi3[A-Z]\w+", dump))


@pytest.mark.parametrize("name", NAMES)
def test_fmi3_binaries_export_the_75_functions_and_linux_needs_glibc_2_17(name, tmp_path):
    with zipfile.ZipFile(fmu3(name)) as z:
        members = z.namelist()
        z.extractall(tmp_path)
    so = tmp_path / "binaries" / "x86_64-linux" / f"{name}.so"
    linux = exported_fmi3(str(so), ["nm", "-D", "--defined-only"])
    assert len(linux) == 75, sorted(linux)
    symbols = subprocess.run(["nm", "-D", "--defined-only", str(so)], check=True,
                             capture_output=True, text=True).stdout
    assert "fmi2" not in symbols, "the FMI 3.0 binary exports no FMI 2.0 function"
    dynamic = subprocess.run(["objdump", "-T", str(so)], check=True, capture_output=True,
                             text=True).stdout
    glibc = {tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)", dynamic)}
    assert glibc and max(glibc) <= (2, 17), sorted(glibc)[-3:]
    dll = f"binaries/x86_64-windows/{name}.dll"
    if dll not in members:
        if CI:
            pytest.fail("no x86_64-windows binary: scripts/build-fmus must build it under CI=true")
        pytest.skip("this build has no win64 binary (scripts/build-fmus says why)")
    if shutil.which("x86_64-w64-mingw32-objdump") is None:
        pytest.skip("x86_64-w64-mingw32-objdump is not installed")
    dump = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", str(tmp_path / dll)], check=True,
                          capture_output=True, text=True).stdout
    table = dump[dump.index("[Ordinal/Name Pointer] Table"):]
    exports = set(re.findall(r"^\s+\[\s*\d+\]\s+(\w+)$", table, re.M))
    assert exports == linux
