"""The win64 FMU binaries under wine64 against the linux64 ones, both as packed in
target/fmu/*.fmu: tests/windows/run builds a small C driver with gcc and with mingw, runs
both FMUs on both platforms (state round trips,
wrong value references, error paths, a parameters.toml given as file:///Z:/...) and compares
the outputs. It skips when wine64 or mingw is missing (unless CI=true, where that fails)."""
import os
import subprocess

import pytest

from conftest import ROOT

RUN = os.path.join(ROOT, "tests", "windows", "run")


def test_win64_binaries_under_wine_match_linux64():
    # A few seconds (a first run creates the wine prefix: about 10 s more).
    try:
        p = subprocess.run([RUN], cwd=ROOT, capture_output=True, text=True, timeout=900)
    except subprocess.TimeoutExpired as e:
        pytest.fail(f"tests/windows/run timed out after {e.timeout} s")
    out = p.stdout.strip()
    if p.returncode == 0 and out.startswith("skipped:"):
        pytest.skip(out)
    assert p.returncode == 0 and "windows-test passed" in out, f"{out}\n{p.stderr}"
