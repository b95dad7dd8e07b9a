"""Studies on a Dask cluster (python/traction_cosim) against the local runner (cosim sweep):
the same table from a LocalCluster of two worker processes on loopback, every case done
after a worker is killed in the middle, an unreachable scheduler refused at once, the
workers' copies checked by hash, the Parquet table read by pandas."""

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest
from distributed import Client, LocalCluster

from conftest import COSIM, ROOT
import traction_cosim
from traction_cosim import sweep as ts

SCENARIO = Path(ROOT) / "scenarios" / "cruise-100.toml"


def sweep_file(directory: Path, stop: float, torque_bands=(100.0, 150.0, 200.0)) -> Path:
    """Six cases of the cruise scenario: three torque bands x two speed references (the
    cruise phase's set-points), with metrics of every kind; the scenario given relative to
    the file, as the Dask runner needs."""
    four = lambda p: ", ".join(f'"motor{k}.{p}"' for k in range(1, 5))  # noqa: E731
    path = directory / "six.toml"
    path.write_text(f"""scenario = "{os.path.relpath(SCENARIO, directory)}"
stop_time = {stop}
[[axes]]
name = "T_band"
set = [{four("T_band")}]
values = [{", ".join(map(str, torque_bands))}]
[[axes]]
name = "omega_ref"
phase = "cruise"
set = [{four("omega_ref")}]
values = [150.0, 153.0]
[[metrics]]
name = "v_end"
final = "car.v"
[[metrics]]
name = "ripple"
std = "motor1.T_e"
from = 0.5
[[metrics]]
name = "h5"
harmonic = "motor1.i_s_a"
order = 5
frequency = "motor1.f_s"
from = 0.5
[[metrics]]
name = "t_fast"
first = "car.v >= 27.6"
""")
    return path


def local_table(path: Path, out: Path) -> pd.DataFrame:
    r = subprocess.run([COSIM, "sweep", str(path), "--output-dir", str(out), "--jobs", "2"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return pd.read_parquet(out / "cases.parquet")


def same_table(a: pd.DataFrame, b: pd.DataFrame):
    """Equal but for the wall times, value for value (NaN where both have none)."""
    pd.testing.assert_frame_equal(a.drop(columns="wall"), b.drop(columns="wall"),
                                  check_exact=True)


@pytest.fixture(scope="module")
def cluster():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as c, Client(c) as client:
        yield c, client


def test_dask_gives_the_local_runners_table_and_resumes(cluster, tmp_path):
    _, client = cluster
    path = sweep_file(tmp_path, 1.0)
    local = local_table(path, tmp_path / "local")
    table = traction_cosim.run_sweep(path, client=client, output_dir=tmp_path / "dask",
                                     progress=False)
    assert list(table["case"]) == list(range(6))
    assert (table["status"] == "ok").all()
    same_table(table, local)
    # The journal holds each case once, the rows as the local runner writes them.
    rows = (tmp_path / "dask" / "cases.csv").read_text().splitlines()
    assert rows[0] == (tmp_path / "local" / "cases.csv").read_text().splitlines()[0]
    assert len(rows) == 7
    # A rerun finds every case in the table and runs none.
    before = (tmp_path / "dask" / "cases.csv").read_text()
    again = traction_cosim.run_sweep(path, client=client, output_dir=tmp_path / "dask")
    same_table(again, table)
    assert (tmp_path / "dask" / "cases.csv").read_text() == before


def test_a_killed_worker_loses_no_case(cluster, tmp_path):
    c, client = cluster
    path = sweep_file(tmp_path, 3.0, torque_bands=(110.0, 160.0, 210.0))
    out = tmp_path / "dask"
    result = {}
    run = threading.Thread(target=lambda: result.update(
        table=traction_cosim.run_sweep(path, client=client, output_dir=out, progress=False)))
    run.start()
    started = time.monotonic()
    journal = out / "cases.csv"
    while not journal.exists() or len(journal.read_text().splitlines()) < 2:
        assert time.monotonic() - started < 120, "no case finished"
        time.sleep(0.01)
    # A worker that holds a case at this moment.
    pids = client.run(os.getpid)
    busy = [w for w, keys in client.processing().items() if keys]
    assert busy, "no worker had a case to lose"
    os.kill(pids[busy[0]], signal.SIGKILL)
    assert len(journal.read_text().splitlines()) - 1 < 6, "the sweep ended before the kill"
    run.join(timeout=300)
    assert not run.is_alive()
    table = result["table"]
    assert list(table["case"]) == list(range(6)) and (table["status"] == "ok").all()
    assert len(journal.read_text().splitlines()) == 7, "a case persisted twice or lost"
    same_table(table, local_table(path, tmp_path / "local"))
    # The nanny restarted the killed worker: the module's cluster has two again.
    client.wait_for_workers(2, timeout=60)


def test_an_unreachable_scheduler_fails_fast_with_one_line(tmp_path):
    path = sweep_file(tmp_path, 1.0)
    started = time.monotonic()
    r = subprocess.run([sys.executable, "-m", "traction_cosim.sweep", str(path), "--output-dir",
                        str(tmp_path / "out"), "--scheduler", "tcp://127.0.0.1:9",
                        "--connect-timeout", "3"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert "cannot reach the Dask scheduler at tcp://127.0.0.1:9 within 3 s" in lines[0]
    assert time.monotonic() - started < 30
    assert not (tmp_path / "out").exists()


def test_a_worker_copy_that_differs_is_refused(tmp_path, monkeypatch):
    path = sweep_file(tmp_path, 1.0)
    b = ts.bundle(Path(COSIM), path)
    monkeypatch.setattr(ts.tempfile, "gettempdir", lambda: str(tmp_path / "worker"))
    base = ts._unpack(b)
    assert ts._sha256((base / b.sweep).read_bytes()) == b.hashes[b.sweep]
    # Another process (or a disk) changed the worker's copy of the sweep file.
    ts._checked.clear()
    (base / b.sweep).write_text((base / b.sweep).read_text().replace("1.0", "2.0"))
    with pytest.raises(ts.SweepError, match="differs from the client's"):
        ts._unpack(b)
    # Absolute paths would make the workers use their own files: refused.
    absolute = tmp_path / "abs.toml"
    absolute.write_text(path.read_text().replace(os.path.relpath(SCENARIO, tmp_path),
                                                 str(SCENARIO)))
    with pytest.raises(ts.SweepError, match="absolute path"):
        ts.bundle(Path(COSIM), absolute)


def test_the_parquet_table_has_typed_columns_and_failed_cases(tmp_path):
    path = sweep_file(tmp_path, 1.0, torque_bands=(150.0, -1.0, 200.0))
    t = local_table(path, tmp_path / "local")
    assert str(t["case"].dtype) == "int64" and str(t["v_end"].dtype) == "float64"
    failed = t[t["status"] == "failed"]
    assert list(failed["case"]) == [2, 3]
    assert failed["error"].str.contains("T_band").all()
    assert failed["v_end"].isna().all()
    ok = t[t["status"] == "ok"]
    assert ok["error"].isna().all()
    # The 150 rad/s reference brakes the car below 27.6 m/s: its t_fast has no value.
    assert ok[ok["omega_ref"] == 150.0]["t_fast"].isna().all()
    assert ok[ok["omega_ref"] == 153.0]["t_fast"].notna().all()
    # The CSV journal says the same.
    csv = pd.read_csv(tmp_path / "local" / "cases.csv").sort_values("case").reset_index(drop=True)
    assert list(csv["status"]) == list(t["status"])


@pytest.mark.parametrize("name,cases", [("traction-adhesion", 18), ("cruise-harmonics", 27)])
def test_the_shipped_studies_are_valid_and_can_be_shipped(name, cases, tmp_path):
    path = Path(ROOT) / "sweeps" / f"{name}.toml"
    r = subprocess.run([COSIM, "sweep", str(path), "--output-dir", str(tmp_path), "--plan"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    plan = json.loads(r.stdout)
    assert plan["cases"] == cases and plan["pending"] == list(range(cases))
    b = ts.bundle(Path(COSIM), path)
    assert sum(n.endswith(".fmu") for n in b.files) == 2


def test_a_task_that_fails_keeps_the_finished_cases_and_the_table(cluster, tmp_path):
    _, client = cluster
    path = sweep_file(tmp_path, 1.0)
    # A cosim that cannot run case 4 (a broken binary on a worker, say).
    wrapper = tmp_path / "cosim-broken"
    wrapper.write_text(f"""#!/bin/sh
case "$*" in *"--run-case 4"*) echo "cosim: cannot run" >&2; exit 3;; esac
exec {COSIM} "$@"
""")
    wrapper.chmod(0o755)
    out = tmp_path / "dask"
    with pytest.raises(ts.SweepError, match="case 4: cosim: cannot run"):
        traction_cosim.run_sweep(path, client=client, output_dir=out, cosim=wrapper,
                                 retries=0, progress=False)
    table = pd.read_parquet(out / "cases.parquet")
    assert 4 not in set(table["case"])
    # What finished before the failure is in both files; a rerun runs only the rest.
    rows = (out / "cases.csv").read_text().splitlines()[1:]
    assert len(rows) == len(table)
    again = traction_cosim.run_sweep(path, client=client, output_dir=out, progress=False)
    assert list(again["case"]) == list(range(6))


def test_the_status_of_a_row_with_commas_in_its_error():
    assert ts._status('3,1.0,,,failed,"motor1: T_band = -1 not in [0.1, 100000]",0.012\n') == "failed"
    assert ts._status("3,1.0,2.5,,ok,,0.012\n") == "ok"
