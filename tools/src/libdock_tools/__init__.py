"""libdock_tools: read libdock SIL logs, score docking runs, draw the study's tables and figures.

The public data-frame API (docs/analysis.md), imported on first use so that the other commands do
not pay for pandas:

    load_runs(SWEEP_DIR)        -> pandas.DataFrame, one row per run of a sweep
    load_run_log(RUN_LCMLOG)    -> {channel: pandas.DataFrame}, one row per message
    export_runs(SWEEP_DIR, OUT) -> writes OUT.parquet / OUT.csv (what `dock-tools export` does)
    export_run_log(LOG, DIR)    -> writes DIR/<CHANNEL>.parquet (or .csv)
"""

__version__ = "0.1.0"

_LAZY = {"load_runs": "frames", "load_run_log": "frames", "export_runs": "export", "export_run_log": "export"}
__all__ = sorted(_LAZY)


def __getattr__(name):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'libdock_tools' has no attribute {name!r}")
    import importlib
    return getattr(importlib.import_module(f".{module}", __name__), name)


def __dir__():
    return sorted(list(globals()) + __all__)
