"""Studies of the traction-drive co-simulation on a Dask cluster.

``run_sweep(path, client=...)`` runs the cases of a ``cosim sweep`` file on the cluster's
workers with the same Rust master (``cosim sweep --run-case K``) and returns the table of
cases as a pandas DataFrame; ``python -m traction_cosim.sweep`` does the same from the
command line. The table is the one ``cosim sweep`` writes locally, in the same folder
layout: ``cases.csv`` (each case appended as it arrives, the journal a rerun resumes from)
and ``cases.parquet``.
"""

__all__ = ["SweepError", "run_sweep"]


def __getattr__(name):
    # Imported on first use, so that `python -m traction_cosim.sweep` runs the module once.
    if name in __all__:
        from . import sweep

        return getattr(sweep, name)
    raise AttributeError(f"module 'traction_cosim' has no attribute {name!r}")
