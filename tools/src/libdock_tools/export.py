"""`dock-tools export`: the runs of a sweep as one Parquet or CSV file (one row per run), a run's
log as one file per channel (one row per message). docs/analysis.md.

Parquet through pyarrow (zstd), self-describing: the file's key-value metadata holds the sweep's
manifest (`libdock.manifest`, JSON) and what was exported (`libdock.export`, JSON: the format, the
source, the row count, the expected runs, whether the sweep was complete, the reader's notes),
each field's metadata its unit (`unit`: columns.py). pandas' own key restores DataFrame.attrs on
pd.read_parquet. CSV through pyarrow's writer: a header row, strings quoted, numbers as the
shortest text that reads back to the same double; it has no place for metadata.

Every file is written under the tools' write rule (safe_write: temporary + rename, no symbolic
link followed, never over a file the command reads).
"""

from __future__ import annotations

import json
import os
import warnings

import pyarrow as pa
import pyarrow.csv as pa_csv
import pyarrow.parquet as pq

from . import __version__, safe_write
from .frames import load_run_log, load_runs
from .logio import RESULTS_CHANNEL, LogWarning, first_channel
from .sweep import SweepError

FORMATS = ("parquet", "csv")
RUNS_FORMAT = "libdock-runs"          # libdock.export "format" of a runs file
CHANNEL_FORMAT = "libdock-channel"    # ... of one channel of a run's log
EXPORT_VERSION = 1
MANIFEST_KEY = b"libdock.manifest"
EXPORT_KEY = b"libdock.export"
PARQUET_COMPRESSION = "zstd"


class ExportUsageError(ValueError):
    """An --out or --format that does not fit the input (the CLI's exit 2, one line)."""


def format_of(path):
    """'parquet' or 'csv' from a file name's extension; None for another one."""
    ext = os.path.splitext(os.fspath(path))[1].lower()
    return {".parquet": "parquet", ".csv": "csv"}.get(ext)


def arrow_table(frame, export_info, manifest=None):
    """The frame as a pyarrow Table with each field's unit and the file's libdock metadata."""
    table = pa.Table.from_pandas(frame, preserve_index=False)
    units = frame.attrs.get("units", {})
    fields = [f.with_metadata({b"unit": units.get(f.name, "").encode()}) for f in table.schema]
    meta = dict(table.schema.metadata or {})
    meta[EXPORT_KEY] = json.dumps(export_info, sort_keys=False).encode()
    if manifest is not None:
        meta[MANIFEST_KEY] = json.dumps(manifest).encode()
    return pa.Table.from_arrays(table.columns, schema=pa.schema(fields, metadata=meta))


def _write(out, name, table, fmt):
    """Writes one table into an open safe_write.OutputDir; returns the path."""
    with out.open(name, "wb") as fh:
        if fmt == "parquet":
            pq.write_table(table, fh, compression=PARQUET_COMPRESSION)
        else:
            pa_csv.write_csv(table, fh)
    return out.file_path(name)


def export_runs(source, out_path):
    """Writes the runs of a sweep (frames.load_runs) to out_path (.parquet or .csv). Returns
    (path, frame); the frame's attrs["notes"] say what the reader worked around and whether the
    sweep was partial (a partial sweep exports the runs it holds)."""
    fmt = format_of(out_path)
    if fmt is None:
        raise ExportUsageError(f"--out {out_path}: the runs are written to a FILE.parquet or FILE.csv")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LogWarning)  # the notes are in frame.attrs["notes"]
        frame = load_runs(source)
    a = frame.attrs
    info = {"format": RUNS_FORMAT, "version": EXPORT_VERSION, "tools_version": __version__, "source": a["source"],
            "rows": a["runs"], "expected_runs": a["expected_runs"], "complete": a["complete"], "notes": a["notes"]}
    table = arrow_table(frame, info, a["manifest"])
    inputs = [os.path.join(a["source"], "manifest.json"), os.path.join(a["source"], "results.lcmlog")]
    if os.path.isfile(source):
        inputs.append(source)
    parent, name = os.path.split(os.path.abspath(os.fspath(out_path)))
    with safe_write.output_dir(parent, inputs=inputs) as out:
        path = _write(out, name, table, fmt)
    return path, frame


def export_run_log(log_path, out_dir, fmt="parquet"):
    """Writes one file per channel of a run's log (frames.load_run_log) into out_dir, named
    <CHANNEL>.parquet or <CHANNEL>.csv. Every name is checked before anything is written.
    Returns (paths, notes)."""
    if fmt not in FORMATS:
        raise ExportUsageError(f"--format {fmt}: one of {', '.join(FORMATS)}")
    if format_of(out_dir) is not None:
        raise ExportUsageError(f"--out {out_dir}: a run's log is written as one file per channel: --out names a "
                               f"directory (and --format parquet|csv the files)")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", LogWarning)
        frames = load_run_log(log_path)
    notes = [str(w.message) for w in caught if issubclass(w.category, LogWarning)]
    tables = {}
    for ch, frame in frames.items():
        a = frame.attrs
        info = {"format": CHANNEL_FORMAT, "version": EXPORT_VERSION, "tools_version": __version__,
                "source": a["source"], "channel": ch, "lcm_type": a["lcm_type"], "rows": len(frame), "notes": notes}
        tables[f"{ch}.{fmt}"] = arrow_table(frame, info)
    with safe_write.output_dir(out_dir, inputs=[log_path]) as out:
        out.check_all(tables)
        paths = [_write(out, name, table, fmt) for name, table in tables.items()]
    return paths, notes


def is_results_log(path):
    """True when a log file's first event is on the results channel (a sweep's results log); a
    run's log starts with another channel. A file whose first header is not sound is read as a
    results log, whose reader names the damage."""
    ch = first_channel(path)
    return ch is None or ch == RESULTS_CHANNEL


def default_out(source, is_runs, fmt="parquet"):
    """runs: <sweep-dir>/runs.parquet; a run's log: <log without .lcmlog>-channels beside it."""
    source = os.fspath(source)
    if is_runs:
        base = source if os.path.isdir(source) else os.path.dirname(os.path.abspath(source))
        return os.path.join(base, f"runs.{fmt}")
    stem = source[:-len(".lcmlog")] if source.endswith(".lcmlog") else source
    return f"{stem}-channels"


def export(source, out=None, fmt=None):
    """What `dock-tools export` does: a directory or a results log -> the runs file; a run's log ->
    the channel files. Returns (paths, notes)."""
    source = os.fspath(source)
    if not os.path.lexists(source):
        raise SweepError(f"{source}: no such sweep directory or log file")
    if os.path.isdir(source) or (os.path.isfile(source) and is_results_log(source)):
        if fmt is not None and out is not None and format_of(out) not in (None, fmt):
            raise ExportUsageError(f"--format {fmt} and --out {out} disagree: the runs file's extension decides")
        path, frame = export_runs(source, out or default_out(source, True, fmt or "parquet"))
        return [path], frame.attrs["notes"]
    if not os.path.isfile(source):
        raise SweepError(f"{source}: not a sweep directory or a log file")
    return export_run_log(source, out or default_out(source, False), fmt or "parquet")
