"""Cases per minute of a sweep run locally (cosim sweep, one case per core) and on a
loopback Dask cluster (traction_cosim, a LocalCluster of as many worker processes), and
Dask's overhead per case: the same sweep, interleaved, medians over the repetitions.

    python scripts/bench_sweep.py [--repeat 3] [--jobs 2] [--long]

Without --long the sweep is study (a), sweeps/traction-adhesion.toml (18 cases of about
2 s each); --long adds a sweep of the whole paper cycle (4 car masses, about 12 s each).
"""

import argparse
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
COSIM = ROOT / "target" / "release" / "cosim"

LONG = """scenario = "{scenario}"
[[axes]]
name = "m_c"
set = ["car.m_c"]
values = [35100.0, 37200.0, 39300.0, 41400.0]
[[metrics]]
name = "v_max"
max = "car.v"
[[metrics]]
name = "E_motor"
integral = "motor1.P_dc"
"""


def local(sweep, out, jobs):
    started = time.monotonic()
    subprocess.run([str(COSIM), "sweep", str(sweep), "--output-dir", str(out), "--jobs",
                    str(jobs)], check=True, capture_output=True)
    return time.monotonic() - started


def dask(sweep, out, client):
    import traction_cosim
    started = time.monotonic()
    traction_cosim.run_sweep(sweep, client=client, output_dir=out, progress=False)
    return time.monotonic() - started


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--long", action="store_true")
    a = p.parse_args()
    from distributed import Client, LocalCluster
    import pandas as pd

    work = Path(tempfile.mkdtemp(prefix="bench-sweep-", dir=ROOT / "target"))
    sweeps = [("study (a)", ROOT / "sweeps" / "traction-adhesion.toml")]
    if a.long:
        long = work / "long.toml"
        long.write_text(LONG.format(scenario=Path("..", "..", "scenarios", "paper-cycle.toml")))
        sweeps.append(("paper cycle x 4", long))
    with LocalCluster(n_workers=a.jobs, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        for name, sweep in sweeps:
            t_local, t_dask = [], []
            for r in range(a.repeat):
                t_local.append(local(sweep, work / f"{name}-local-{r}", a.jobs))
                t_dask.append(dask(sweep, work / f"{name}-dask-{r}", client))
            table = pd.read_parquet(work / f"{name}-local-0" / "cases.parquet")
            n, case = len(table), table["wall"].median()
            ml, md = statistics.median(t_local), statistics.median(t_dask)
            per_case = (md - ml) * a.jobs / n
            print(f"{name}: {n} cases, median case {case:.2f} s wall; "
                  f"local {n / ml * 60:.1f} cases/min (median of {a.repeat}: {ml:.1f} s), "
                  f"Dask {n / md * 60:.1f} cases/min ({md:.1f} s); Dask/local {md / ml:.3f}, "
                  f"overhead {per_case:+.3f} s per case ({100 * per_case / case:+.1f} % of a case)")
            print(f"  local runs {', '.join(f'{t:.1f}' for t in t_local)} s; "
                  f"Dask runs {', '.join(f'{t:.1f}' for t in t_dask)} s")


if __name__ == "__main__":
    main()
