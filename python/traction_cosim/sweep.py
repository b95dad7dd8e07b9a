"""Run a ``cosim sweep`` file on a Dask cluster.

    python -m traction_cosim.sweep SWEEP.toml --output-dir DIR --scheduler tcp://HOST:8786
    python -m traction_cosim.sweep SWEEP.toml --output-dir DIR --local 2

How a case reaches a worker: the client ships the ``cosim`` binary, the sweep file, its
scenario and the FMUs the scenario names (one bundle, broadcast to every worker once), and
each worker unpacks it into its temporary folder under the bundle's SHA-256 and checks every
file against the client's hashes before it runs a case; no shared file system is needed,
and a worker never runs a copy that differs from the client's. The task functions travel by
value (cloudpickle), so a worker needs only ``dask`` and ``distributed`` installed, and a
Linux x86-64 machine that runs the client's ``cosim`` binary.

Each task runs ``cosim sweep SWEEP --run-case K`` and returns the case's row of the table;
the client appends it to ``DIR/cases.csv`` (flushed to disk) as it arrives, so a finished
case is never lost. A task whose worker dies is run again elsewhere (Dask's
``distributed.scheduler.allowed-failures``); one that fails is retried ``retries`` times.
A rerun resumes: ``cosim sweep --plan`` names the cases the table does not hold yet. At
the end ``cosim sweep --no-run`` writes ``DIR/cases.parquet`` from the journal, the same
writer as the local runner's.
"""

from __future__ import annotations

import argparse
import csv
import fcntl
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path

LOCK = ".cosim.lock"
"""The output folder's lock, the one ``cosim`` takes (flock), so that a local run and a
Dask run never write one table at once."""


class SweepError(RuntimeError):
    """A sweep that cannot run as asked; the message is one line naming the culprit."""


@dataclass(frozen=True)
class Bundle:
    """What a worker needs to run the cases: files by path relative to a common root,
    their SHA-256, and which of them are the binary and the sweep file."""

    files: dict
    hashes: dict
    digest: str
    cosim: str
    sweep: str


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def find_cosim(cosim: str | os.PathLike | None = None) -> Path:
    """The ``cosim`` binary: the one given, ``$COSIM``, the repository's
    ``target/release/cosim``, or ``cosim`` on the PATH."""
    candidates = [cosim, os.environ.get("COSIM"),
                  Path(__file__).resolve().parents[2] / "target" / "release" / "cosim",
                  shutil.which("cosim")]
    for c in candidates:
        if c and Path(c).is_file() and os.access(c, os.X_OK):
            return Path(c).resolve()
    raise SweepError("no cosim binary: build it (cargo build --release -p cosim), "
                     "or give --cosim PATH or $COSIM")


def _reason(r: subprocess.CompletedProcess) -> str:
    """The one-line reason a cosim command failed: its last line on standard error."""
    lines = r.stderr.strip().splitlines() or [f"exit status {r.returncode}"]
    return lines[-1]


def _cosim(cosim: Path, *args: str) -> str:
    r = subprocess.run([str(cosim), *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise SweepError(_reason(r))
    return r.stdout


def bundle(cosim: Path, sweep: Path) -> Bundle:
    """The files of a sweep's cases (binary, sweep file, scenario, FMUs) and their hashes."""
    sweep = sweep.resolve()
    try:
        spec = tomllib.loads(sweep.read_text())
        scenario = (sweep.parent / spec["scenario"]).resolve()
        fmus = tomllib.loads(scenario.read_text())["fmus"]
    except (OSError, KeyError, tomllib.TOMLDecodeError) as e:
        raise SweepError(f"{sweep}: cannot read its scenario's FMUs: {e}") from None
    # The files keep their places relative to one another on the workers.
    for what, p in [("scenario", spec["scenario"])] + [(f"fmu '{k}'", v) for k, v in fmus.items()]:
        if Path(p).is_absolute():
            raise SweepError(f"{sweep}: {what} is given as the absolute path {p}: the Dask "
                             "runner ships the files, give it relative (the scenario to the "
                             "sweep file, an FMU to the scenario)")
    paths = [cosim, sweep, scenario] + [(scenario.parent / p).resolve() for p in fmus.values()]
    root = Path(os.path.commonpath([p.parent for p in paths]))
    files = {str(p.relative_to(root)): p.read_bytes() for p in paths}
    hashes = {name: _sha256(data) for name, data in files.items()}
    digest = _sha256(json.dumps(sorted(hashes.items())).encode())
    return Bundle(files, hashes, digest, str(cosim.relative_to(root)), str(sweep.relative_to(root)))


# Bundles this worker process has unpacked and checked.
_checked: dict = {}


def _unpack(b: Bundle) -> Path:
    """The worker's copy of the bundle: unpacked once per machine (into a private folder,
    renamed into place), every file checked against the client's hash once per process."""
    if b.digest in _checked:
        return _checked[b.digest]
    base = Path(tempfile.gettempdir()) / "traction_cosim" / b.digest
    if not base.is_dir():
        base.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{b.digest[:12]}-", dir=base.parent))
        for name, data in b.files.items():
            p = tmp / name
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_bytes(data)
        (tmp / b.cosim).chmod(0o755)
        try:
            tmp.rename(base)
        except OSError:
            # Another worker process on this machine unpacked it first.
            shutil.rmtree(tmp, ignore_errors=True)
    for name, want in b.hashes.items():
        got = _sha256((base / name).read_bytes()) if (base / name).is_file() else "missing"
        if got != want:
            raise SweepError(f"worker copy {base / name} differs from the client's "
                             f"(sha256 {got[:16]}, client {want[:16]})")
    _checked[b.digest] = base
    return base


def _run_case(b: Bundle, k: int) -> tuple:
    """A task: case ``k`` with the worker's checked copy of the binary; its row."""
    base = _unpack(b)
    r = subprocess.run([str(base / b.cosim), "sweep", str(base / b.sweep), "--run-case", str(k)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise SweepError(f"case {k}: {_reason(r)}")
    return k, r.stdout


class _Lock:
    """The output folder's flock, as ``cosim`` takes it: the file is removed on release, so
    a lock is good only on the file still at the path."""

    def __init__(self, directory: Path):
        self.path = directory / LOCK
        self.fd = None

    def __enter__(self):
        for _ in range(100):
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                os.close(fd)
                raise SweepError(f"{self.path.parent} is in use by another cosim run "
                                 f"(it holds {LOCK})") from None
            try:
                same = os.stat(self.path).st_ino == os.fstat(fd).st_ino
            except FileNotFoundError:
                same = False
            if same:
                self.fd = fd
                return self
            os.close(fd)
        raise SweepError(f"cannot lock {self.path}")

    def __exit__(self, *exc):
        try:
            os.unlink(self.path)
        finally:
            os.close(self.fd)


def run_sweep(path, client=None, output_dir=None, cosim=None, retries=2, progress=True,
              retry_failed=False):
    """Runs the cases of the sweep file ``path`` that ``output_dir``'s table does not hold
    yet (with ``retry_failed``, also those it holds as failed) on the Dask ``client``'s
    workers (a ``LocalCluster`` of the machine's cores when ``client`` is None) and returns
    the whole table as a pandas DataFrame, by case.

    ``output_dir`` defaults to ``results/sweeps/<sweep file's stem>``. Raises
    :class:`SweepError` for a sweep that cannot run (a bad file, a busy folder, a case whose
    task failed ``retries + 1`` times); the cases that finished stay in the table, and
    ``cases.parquet`` is written from it whatever happens."""
    import pandas as pd

    path = Path(path)
    cosim = find_cosim(cosim)
    out = Path(output_dir) if output_dir is not None else Path("results") / "sweeps" / path.stem
    out.mkdir(parents=True, exist_ok=True)
    plan_args = ["sweep", str(path), "--output-dir", str(out), "--plan"]
    plan = json.loads(_cosim(cosim, *plan_args, *(["--retry-failed"] if retry_failed else [])))
    if plan["record"]:
        raise SweepError(f"{path}: record = true: per-case recordings are written by the "
                         "local runner (cosim sweep) only")
    pending = plan["pending"]
    try:
        if pending:
            own = client is None
            if own:
                from distributed import Client, LocalCluster
                cluster = LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1,
                                       dashboard_address=None)
                client = Client(cluster)
            try:
                _submit(client, cosim, path, out, plan, pending, retries, progress)
            finally:
                if own:
                    client.close()
                    cluster.close()
    finally:
        # The table of what finished, also after a failure or an interruption.
        _cosim(cosim, "sweep", str(path), "--output-dir", str(out), "--no-run")
    return pd.read_parquet(out / "cases.parquet")


def _status(line: str) -> str:
    """The status field of a row of the table (an error message may hold commas)."""
    return next(csv.reader([line]))[-3]


def _submit(client, cosim, path, out, plan, pending, retries, progress):
    import cloudpickle
    from distributed import as_completed

    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    b = bundle(cosim, path)
    shipped = client.scatter(b, broadcast=True, hash=False)
    started = time.monotonic()
    futures = [client.submit(_run_case, shipped, k, key=f"cosim-case-{b.digest[:12]}-{k}",
                             retries=retries, pure=False)
               for k in pending]
    done, failed, total = plan["cases"] - len(pending), 0, plan["cases"]
    written = set()
    with _Lock(out), open(out / "cases.csv", "a") as table:
        def persist(fut):
            nonlocal done, failed
            k, line = fut.result()
            table.write(line)
            table.flush()
            os.fsync(table.fileno())
            written.add(fut.key)
            done += 1
            status = _status(line)
            failed += status == "failed"
            if progress:
                ran = len(written)
                eta = (time.monotonic() - started) / ran * (len(pending) - ran)
                print(f"cases {done}/{total} done, {failed} failed, ETA {eta:.0f} s "
                      f"(case {k} {status})", file=sys.stderr, flush=True)

        try:
            for fut in as_completed(futures, with_results=False):
                try:
                    persist(fut)
                except Exception as e:
                    raise SweepError(str(e).splitlines()[0] if str(e) else repr(e)) from None
        except BaseException:
            # Keep what finished before the failure or the interruption, stop the rest.
            for fut in futures:
                if fut.key not in written and fut.status == "finished":
                    persist(fut)
            client.cancel([f for f in futures if f.key not in written])
            raise


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m traction_cosim.sweep",
                                description="Runs a cosim sweep file on a Dask cluster and "
                                            "writes DIR/cases.csv and DIR/cases.parquet.")
    p.add_argument("sweep", type=Path)
    p.add_argument("--output-dir", type=Path, required=True)
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", help="the scheduler's address, tcp://HOST:8786")
    where.add_argument("--local", type=int, metavar="N",
                       help="start a LocalCluster of N worker processes on this machine")
    p.add_argument("--cosim", help="the cosim binary (default: $COSIM, target/release/cosim, PATH)")
    p.add_argument("--retries", type=int, default=2, help="retries of a failed task (default 2)")
    p.add_argument("--retry-failed", action="store_true",
                   help="run the cases the table holds as failed again")
    p.add_argument("--connect-timeout", type=float, default=5.0,
                   help="seconds to reach the scheduler (default 5)")
    a = p.parse_args(argv)
    prog = "traction_cosim.sweep"
    from distributed import Client, LocalCluster
    cluster = None
    try:
        if a.local is not None:
            if a.local < 1:
                raise SweepError(f"--local {a.local}: at least one worker")
            cluster = LocalCluster(n_workers=a.local, threads_per_worker=1, processes=True,
                                   host="127.0.0.1", dashboard_address=None)
            client = Client(cluster)
        else:
            try:
                client = Client(a.scheduler, timeout=a.connect_timeout)
            except (OSError, TimeoutError, ValueError) as e:
                reason = str(e).splitlines()[0] if str(e) else type(e).__name__
                raise SweepError(f"cannot reach the Dask scheduler at {a.scheduler} within "
                                 f"{a.connect_timeout:g} s: {reason}") from None
        try:
            workers = len(client.scheduler_info().get("workers", {}))
            started = time.monotonic()
            table = run_sweep(a.sweep, client, a.output_dir, a.cosim, a.retries,
                              retry_failed=a.retry_failed)
            wall = time.monotonic() - started
        finally:
            client.close()
        ok = int((table["status"] == "ok").sum())
        print(f"{len(table)} cases in the table ({ok} ok, {len(table) - ok} failed); "
              f"{wall:.1f} s wall on {workers} workers")
        print(f"wrote {a.output_dir / 'cases.csv'}\nwrote {a.output_dir / 'cases.parquet'}")
        return 0
    except SweepError as e:
        print(f"{prog}: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{prog}: interrupted; the finished cases are in {a.output_dir / 'cases.csv'}",
              file=sys.stderr)
        return 130
    finally:
        if cluster is not None:
            cluster.close()


if __name__ == "__main__":
    sys.exit(main())
