"""A study's results database (erythro sweep, erythro calibrate), read-only."""

from __future__ import annotations

import io
from typing import Optional, Sequence

from . import _erythro


def read_results(path: str, *, with_curves: bool = False) -> list:
    """The stored cases of a study database, in the study's order: one dict per case with hash,
    position, label, scenario, status, exit_code, message, inputs, args, summary (the case's
    summary.json, or None), erythro_version, wall_s, worker and, with_curves, curves
    ({file name: columns as numpy arrays})."""
    rows = _erythro.read_cases(str(path), bool(with_curves))
    if with_curves:
        from ._scenarios import read_csv_text
        for r in rows:
            r["curves"] = {name: read_csv_text(text) for name, text in r["curves"].items()}
    return rows


def results_table(path: str, columns: Optional[Sequence[str]] = None):
    """The table `erythro results` prints (one row per case: position, hash, status, exit_code,
    label, in:<input>, the summary numbers, wall_s, worker, message) as a pandas DataFrame where
    pandas is installed (Debian python3-pandas), else as a list of dicts."""
    text = _erythro.results_csv(str(path), list(columns or []))
    try:
        import pandas
    except ImportError:
        import csv
        return list(csv.DictReader(io.StringIO(text)))
    return pandas.read_csv(io.StringIO(text))


def cli_path() -> str:
    """The erythro executable: $ERYTHRO_CLI, else the one of this build tree
    (build/<preset>/erythro beside build/<preset>/python) or of this installation
    (<prefix>/bin/erythro), else `erythro` on PATH."""
    import os
    import pathlib
    import shutil

    env = os.environ.get("ERYTHRO_CLI")
    if env:
        return env
    module = pathlib.Path(_erythro.__file__).resolve()
    # build/<preset>/python/erythro/ -> build/<preset>/erythro; cmake --install's
    # <prefix>/lib/python3.X/dist-packages/erythro/ -> <prefix>/bin/erythro.
    up = module.parents
    candidates = ([up[2] / "erythro"] if len(up) > 2 else []) + ([up[4] / "bin" / "erythro"] if len(up) > 4 else [])
    for here in candidates:
        if here.is_file() and os.access(here, os.X_OK):
            return str(here)
    found = shutil.which("erythro")
    if found:
        return found
    raise _erythro.Error("the erythro executable was not found: set ERYTHRO_CLI or put erythro on PATH "
                         "(a sweep runs its cases as erythro processes)")


def sweep(study: str, *, jobs: Optional[int] = None, retry: Optional[Sequence[str]] = None,
          max_cases: Optional[int] = None, verbose: bool = False) -> str:
    """Runs a study file's cases (`erythro sweep STUDY`, its cases as erythro processes over the
    cores, each stored as it finishes; a rerun skips what is stored) and returns the path of its
    results database (by default <study dir>/<study name>.sqlite), for read_results / results_table."""
    import os

    from ._model import _input_error

    study = os.fspath(study)
    if not os.path.isfile(study):
        raise _input_error("study", study, "an existing study file (TOML, erythro sweep)")
    args = ["sweep", study]
    if jobs is not None:
        args += ["--jobs", str(int(jobs))]
    for status in retry or []:
        args += ["--retry", status]
    if max_cases is not None:
        args += ["--max-cases", str(int(max_cases))]
    return _run_cli_json(args, f"sweep {study}", verbose)["database"]


def calibrate(calibration: str, *, jobs: Optional[int] = None, out: Optional[str] = None,
              verbose: bool = False) -> dict:
    """Runs a calibration file (`erythro calibrate CAL`: its evaluations as erythro processes over
    the cores, each stored in the calibration's database beside the file, so a rerun reuses them)
    and returns its summary (fitted set with uncertainties, targets, residual counts, verdict).
    out: also write summary.json and residuals.csv there."""
    import os

    from ._model import _input_error

    calibration = os.fspath(calibration)
    if not os.path.isfile(calibration):
        raise _input_error("calibration", calibration, "an existing calibration file (TOML, erythro calibrate)")
    args = ["calibrate", calibration]
    if jobs is not None:
        args += ["--jobs", str(int(jobs))]
    if out is not None:
        args += ["--out", os.fspath(out)]
    return _run_cli_json(args, f"calibrate {calibration}", verbose)


def _run_cli_json(args: list, what: str, verbose: bool) -> dict:
    """Runs the erythro executable with args (quiet unless verbose) and returns its stdout's JSON;
    an exit other than 0 or 3 (not converged / not all ok) raises Error with the last message."""
    import json
    import subprocess

    if not verbose:
        args = args + ["--quiet"]
    done = subprocess.run([cli_path()] + args, stdout=subprocess.PIPE, stderr=None if verbose else subprocess.PIPE,
                          text=True)
    if done.returncode not in (0, 3):
        tail = (done.stderr or "").strip().splitlines()[-1:] or [f"exit {done.returncode}"]
        raise _erythro.Error(f"erythro {what} failed (exit {done.returncode}): {tail[0]}")
    return json.loads(done.stdout)
