"""The shipped measured-curve calibration (calibrations/measured-afm.toml): its synthetic curve
comes back from its script, and the fit recovers the set the curve was made from."""

import json
import math
import pathlib
import shutil
import subprocess
import sys

import pytest

import erythro

ROOT = pathlib.Path(__file__).resolve().parents[2]
TRUTH = {"k_B": 4.2e-15, "k_L": 2.5e-4}  # calibrations/measured/make_measured_afm.py


def test_the_measured_curve_is_what_its_script_makes(tmp_path):
    out = tmp_path / "made.csv"
    subprocess.run([sys.executable, str(ROOT / "calibrations/measured/make_measured_afm.py"), str(out)], check=True,
                   capture_output=True)
    assert out.read_text() == (ROOT / "calibrations/measured/measured_afm.csv").read_text()


def test_the_fit_recovers_the_truth_within_its_uncertainty(cli, tmp_path):
    shutil.copy(ROOT / "calibrations/measured-afm.toml", tmp_path)
    shutil.copytree(ROOT / "calibrations/measured", tmp_path / "measured")
    done = subprocess.run([cli, "calibrate", str(tmp_path / "measured-afm.toml"), "--jobs", "2", "--quiet"],
                          check=True, capture_output=True, text=True)
    r = json.loads(done.stdout)
    assert r["converged"] and r["all_within_error"] and r["residuals"] == 19
    assert r["cost"] < 0.1 * r["cost_start"]
    for c in r["coefficients"]:
        off = abs(math.log(c["fitted"] / TRUTH[c["key"]]))
        assert off < 3 * c["log_sd"], (c["key"], c["fitted"], c["log_sd"])
    kb = next(c for c in r["coefficients"] if c["key"] == "k_B")
    assert kb["log_sd"] < 0.05  # the AFM curve determines the bending coefficient to a few percent
