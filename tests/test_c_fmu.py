"""The master on an FMU it did not generate: a small FMU written in C (tests/c-fmu),
compiled here with gcc against fmpy's bundled FMI 2.0 headers, driven by `cosim simulate`."""
import os
import shutil
import subprocess
import zipfile

import fmpy
import pytest
from fmpy.util import read_csv
from fmpy.validation import validate_fmu

from conftest import ROOT

HERE = os.path.join(ROOT, "tests", "c-fmu")
COSIM = os.path.join(ROOT, "target", "release", "cosim")


@pytest.fixture(scope="module")
def gain_fmu(tmp_path_factory):
    if shutil.which("gcc") is None:
        pytest.fail("gcc is needed to build the C test FMU")
    d = tmp_path_factory.mktemp("gain")
    so = d / "Gain.so"
    headers = os.path.join(os.path.dirname(fmpy.__file__), "c-code")
    subprocess.run(["gcc", "-shared", "-fPIC", "-O2", "-I", headers, os.path.join(HERE, "gain.c"), "-o", str(so)],
                   check=True)
    fmu = d / "Gain.fmu"
    with zipfile.ZipFile(fmu, "w") as z:
        z.write(os.path.join(HERE, "modelDescription.xml"), "modelDescription.xml")
        z.write(so, "binaries/linux64/Gain.so")
    return fmu


def test_the_c_fmu_is_valid_for_fmpy(gain_fmu):
    assert validate_fmu(str(gain_fmu)) == []


def test_cosim_drives_the_c_fmu(tmp_path, gain_fmu):
    s = tmp_path / "gain.toml"
    s.write_text(f"""[fmus]
gain = "{gain_fmu}"
[[instances]]
name = "g"
fmu = "gain"
parameters = {{ k = 2.5 }}
[simulation]
step = 0.01
stop_time = 2.0
[[phases]]
name = "u = 2"
duration = 1.0
[phases.set]
"g.u" = 2.0
[[phases]]
name = "u = -1"
duration = 1.0
[phases.set]
"g.u" = -1.0
[[record]]
file = "g.csv"
interval = 0.1
variables = ["g.y"]
""")
    subprocess.run([COSIM, "simulate", str(s), "--output-dir", str(tmp_path)], check=True, capture_output=True)
    r = read_csv(str(tmp_path / "g.csv"))
    # y' = k u: 2.5 * 2 for 1 s, then 2.5 * (-1) for 1 s.
    assert abs(r["g.y"][r["time"] == 1.0][0] - 5.0) < 1e-9
    assert abs(r["g.y"][-1] - 2.5) < 1e-9
    info = subprocess.run([COSIM, "info", str(gain_fmu)], check=True, capture_output=True, text=True).stdout
    assert "Gain" in info and "1 inputs" in info and "1 outputs" in info
