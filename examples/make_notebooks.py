"""Writes the example notebooks (examples/*.ipynb) from the cells below, outputs cleared.

    /usr/bin/python3 examples/make_notebooks.py      # after editing a cell here

The notebooks are executed by the test suite (ctest Examples.NotebooksExecute:
tests/examples/notebooks_test.sh), each saving its figure as a PNG into $ERYTHRO_EXAMPLES_OUT
(default: the working directory).
"""

import pathlib

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = pathlib.Path(__file__).resolve().parent

SETUP = """\
import os
import numpy as np
import matplotlib.pyplot as plt
import erythro

out = os.environ.get("ERYTHRO_EXAMPLES_OUT", ".")
print("erythro", erythro.__version__)"""

NOTEBOOKS = {
    "01_rest_evans_fung": [
        new_markdown_cell(
            "# The resting discocyte against Evans and Fung\n\n"
            "The thesis's 3D resting-shape case (Table 3.3): a sphere of 1922 particles relaxes to the "
            "discocyte at reduced volume 0.6. Its cross-section is compared with the Evans–Fung (1972) "
            "mean shape and Ponder's (1948) — the same comparison `erythro rest` writes into its "
            "report (thesis Fig. 3.9)."),
        new_code_cell(SETUP),
        new_code_cell(
            'r = erythro.rest(preset="T3.3", n=1922)\n'
            's = r.summary\n'
            'print(f"converged {s[\'converged\']}: D = {s[\'diameter_um\']:.3f} um, thickness max '
            '{s[\'thickness_max_um\']:.3f} / centre {s[\'thickness_min_um\']:.3f} um, {s[\'concavity\']} '
            '{s[\'branch\']}")\n'
            'print(f"Evans-Fung deviation: rms {s[\'evans_fung\'][\'rms_um\']:.3f} um, max '
            '{s[\'evans_fung\'][\'max_um\']:.3f} um")'),
        new_code_cell(
            'prof, ef, po = r.curves["profile"], r.curves["evans_fung"], r.curves["ponder"]\n'
            '# The shape in its principal frame (numpy): the axis of symmetry (least spread) along z.\n'
            'x = r.mesh("shape.vtp").positions\n'
            'x = x - x.mean(axis=0)\n'
            'w, v = np.linalg.eigh(x.T @ x)\n'
            'x = x @ v[:, ::-1]\n'
            'fig, (a, b) = plt.subplots(1, 2, figsize=(11, 3.6), gridspec_kw={"width_ratios": [2, 1]})\n'
            'a.plot(prof["x_um"], prof["z_um"], label="erythro, T3.3, N = 1922")\n'
            'a.plot(ef["x_um"], ef["z_um"], "k--", label="Evans & Fung 1972")\n'
            'a.plot(po["x_um"], po["z_um"], ":", color="grey", label="Ponder 1948")\n'
            'a.set_aspect("equal"); a.set_xlabel("x (um)"); a.set_ylabel("z (um)")\n'
            'a.set_title("cross-section through the axis"); a.legend(fontsize=8)\n'
            'b.scatter(x[:, 0], x[:, 1], s=1, c=x[:, 2], cmap="coolwarm")\n'
            'b.set_aspect("equal"); b.set_xlabel("x (um)"); b.set_ylabel("y (um)")\n'
            'b.set_title("particles, coloured by height")\n'
            'fig.tight_layout()\n'
            'fig.savefig(os.path.join(out, "rest_evans_fung.png"), dpi=110)'),
    ],
    "02_afm_indentation": [
        new_markdown_cell(
            "# AFM indentation of the adhered cell, with Hertz-family fits\n\n"
            "The thesis's validated AFM case (Table 4.1, 3D): the resting cell adhered to a substrate, "
            "indented at its centre by a 5 µm sphere to 200 nm. The force–depth curve is then fitted "
            "with the Hertz-family models from Python (`erythro.hertz_fit`), as one would fit a "
            "measured curve; the scenario's own fits (summary.json) are the same numbers."),
        new_code_cell(SETUP),
        new_code_cell(
            'r = erythro.indent(preset="T4.1-3D", n=482, depth_max="200nm", depth_step="10nm")\n'
            'c = r.curves["curve"]\n'
            'depth_um, force_pN = c["depth_nm"] * 1e-3, c["resultant_force_nN"] * 1e3\n'
            'h = r.summary["hertz"]["dimitriadis"]["height_um"]\n'
            'fits = erythro.hertz_fit(depth_um, force_pN, "all", radius_um=2.5, height_um=h)\n'
            'for name, f in fits.items():\n'
            '    own = r.summary["hertz"].get(name, {}).get("E_kPa")\n'
            '    print(f"{name:22s} E = {f[\'E_kPa\']:7.3f} kPa   rms {f[\'rms_relative\']:.3f}   '
            '(the scenario\'s own fit: {\'-\' if own is None else format(own, \'.3f\')} kPa)")'),
        new_code_cell(
            'fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))\n'
            'a.plot(c["depth_nm"], force_pN * 1e-3, "ko", ms=4, label="erythro, T4.1-3D, N = 482")\n'
            'a.plot(c["depth_nm"], c["reference_eq4_1_nN"], "c-", label="thesis Eq. 4.1 (experiment fit)")\n'
            'fine = np.linspace(0, depth_um.max(), 200)\n'
            'for name, f in fits.items():\n'
            '    a.plot(fine * 1e3, erythro.hertz_force(name, fine, f["E_Pa"], radius_um=2.5, height_um=h) * 1e-3,\n'
            '           lw=1, label=f"{name}: {f[\'E_kPa\']:.2f} kPa")\n'
            '    b.plot(c["depth_nm"], (erythro.hertz_force(name, depth_um, f["E_Pa"], radius_um=2.5, height_um=h) '
            '- force_pN) * 1e-3, ".-", lw=1, label=name)\n'
            'a.set_xlabel("depth (nm)"); a.set_ylabel("force (nN)"); a.legend(fontsize=7)\n'
            'b.axhline(0, color="k", lw=0.5); b.set_xlabel("depth (nm)"); b.set_ylabel("model - erythro (nN)")\n'
            'b.set_title("residuals"); b.legend(fontsize=7)\n'
            'fig.tight_layout()\n'
            'fig.savefig(os.path.join(out, "afm_indentation.png"), dpi=110)'),
    ],
    "03_stretch_dao": [
        new_markdown_cell(
            "# Optical-tweezer stretching against Dao et al. (2003)\n\n"
            "Thesis Ch. 6: two 4.12 µm beads attached at the ends of the discocyte, the unloaded "
            "separation found, then stretched. The axial and transverse diameters against the force "
            "per bead are compared with Dao et al.'s linear fits to their measurements."),
        new_code_cell(SETUP),
        new_code_cell(
            'r = erythro.stretch(preset="T6.1", n=482, stretch_max="7um", stretch_step="1um")\n'
            'c = r.curves["curve"]\n'
            'print(f"rest with beads: axial {r.summary[\'rest_axial_um\']:.3f} um, transverse '
            '{r.summary[\'rest_transverse_um\']:.3f} um; at 7 um: {r.summary[\'force_at_max_pN\']:.1f} pN")'),
        new_code_cell(
            'f = np.linspace(0, c["force_pN"].max(), 50)\n'
            'fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))\n'
            'a.plot(c["force_pN"], c["axial_um"], "o-", label="axial (erythro)")\n'
            'a.plot(c["force_pN"], c["transverse_um"], "s-", label="transverse (erythro)")\n'
            'a.plot(f, 0.016 * f + 7.6165, "k--", lw=1, label="Dao et al. 2003, axial")\n'
            'a.plot(f, -0.0059 * f + 6.7801, "k:", lw=1, label="Dao et al. 2003, transverse")\n'
            'a.set_xlabel("force per bead (pN)"); a.set_ylabel("diameter (um)"); a.legend(fontsize=8)\n'
            'for k, (t, m) in enumerate(r.shapes[:: max(1, len(r.shapes) // 4)]):\n'
            '    x = m.positions\n'
            '    b.scatter(x[:, 0], x[:, 1] - 9 * k, s=0.5)\n'
            '    b.text(x[:, 0].max() + 0.5, -9 * k, f"{t:.0f} um", va="center", fontsize=8)\n'
            'b.set_aspect("equal"); b.set_xlabel("x (um), the pull axis"); b.set_yticks([])\n'
            'b.set_title("the cell seen along the optical axis, by stretch")\n'
            'fig.tight_layout()\n'
            'fig.savefig(os.path.join(out, "stretch_dao.png"), dpi=110)'),
    ],
    "04_sweep": [
        new_markdown_cell(
            "# A small sweep, read back and plotted\n\n"
            "A study file varies the 2D bending coefficient of the thesis's indentation preset; "
            "`erythro.sweep` runs its cases (as `erythro sweep` does: one process per case over the "
            "cores, each stored in the study's SQLite database as it finishes, a rerun skipping what "
            "is stored), and the database is read back into rows (a pandas DataFrame where pandas is "
            "installed)."),
        new_code_cell(SETUP),
        new_code_cell(
            'study = os.path.join(out, "bending_sweep.toml")\n'
            'with open(study, "w") as f:\n'
            '    f.write("""\n'
            '[study]\n'
            'name = "bending_sweep"\n'
            'scenario = "rest"\n'
            'keep_outputs = false\n'
            '[fixed]\n'
            'preset = "T4.1-2D"\n'
            'n = 100\n'
            '[vary]\n'
            '"scale.k_b" = { from = 0.01, to = 100, count = 5, spacing = "log" }\n'
            '""")\n'
            'db = erythro.sweep(study)\n'
            'rows = erythro.read_results(db)\n'
            'for row in rows:\n'
            '    s = row["summary"]\n'
            '    print(row["label"], row["status"], f"D {s[\'diameter_um\']:.3f} um, centre {s[\'thickness_min_um\']:.3f} um")'),
        new_code_cell(
            'k = [float(row["inputs"]["scale.k_b"]) for row in rows]\n'
            'fig, ax = plt.subplots(figsize=(6, 4))\n'
            'for key, label in (("diameter_um", "diameter"), ("thickness_max_um", "max thickness"),\n'
            '                   ("thickness_min_um", "centre thickness")):\n'
            '    ax.plot(k, [row["summary"][key] for row in rows], "o-", label=label)\n'
            'ax.set_xscale("log"); ax.set_xlabel("k_b / k_b(T4.1-2D)"); ax.set_ylabel("um"); ax.legend()\n'
            'ax.set_title("2D resting shape against the bending coefficient")\n'
            'fig.tight_layout()\n'
            'fig.savefig(os.path.join(out, "sweep.png"), dpi=110)\n'
            'table = erythro.results_table(db)\n'
            'print(type(table).__name__, len(table), "rows")'),
    ],
    "05_measured_curve": [
        new_markdown_cell(
            "# Fitting a measured AFM curve\n\n"
            "A force–depth curve in a CSV file whose column names carry their units "
            "(`depth_nm, force_pN, sigma_pN`) is first fitted with the Hertz family, then used as the "
            "target of a calibration of the CGPM's bending and stretch coefficients "
            "(`calibrations/measured-afm.toml`, its target `data = \"measured/measured_afm.csv\"`). "
            "The curve is synthetic — made by `calibrations/measured/make_measured_afm.py` from "
            "k_B = 4.2e-15 J/rad and k_L = 2.5e-4 N/m plus noise of the σ in its third column — so the "
            "fitted set can be compared with the truth."),
        new_code_cell(SETUP),
        new_code_cell(
            'import json, pathlib, shutil\n'
            '# The repository: $ERYTHRO_SOURCE_DIR, the tree of this build (build/<preset>/python/erythro),\n'
            '# or the working directory (examples/) and its parent.\n'
            'here = pathlib.Path.cwd()\n'
            'candidates = [pathlib.Path(os.environ.get("ERYTHRO_SOURCE_DIR", here)),\n'
            '              pathlib.Path(erythro.__file__).resolve().parents[4], here, here.parent]\n'
            'root = next(p for p in candidates if (p / "calibrations" / "measured-afm.toml").is_file())\n'
            'work = pathlib.Path(out) / "measured-afm"\n'
            'shutil.rmtree(work, ignore_errors=True)\n'
            'shutil.copytree(root / "calibrations" / "measured", work / "measured")\n'
            'shutil.copy(root / "calibrations" / "measured-afm.toml", work)\n'
            'm = np.genfromtxt(work / "measured" / "measured_afm.csv", delimiter=",", names=True)\n'
            'fits = erythro.hertz_fit(m["depth_nm"] * 1e-3, m["force_pN"], "all", radius_um=2.5, height_um=2.2)\n'
            'for name, f in fits.items():\n'
            '    print(f"{name:22s} E = {f[\'E_kPa\']:.3f} kPa, rms {f[\'rms_relative\']:.3f}")'),
        new_code_cell(
            'r = erythro.calibrate(work / "measured-afm.toml", out=work / "out")\n'
            'truth = {"k_B": 4.2e-15, "k_L": 2.5e-4}\n'
            'for c in r["coefficients"]:\n'
            '    off = np.log(c["fitted"] / truth[c["key"]]) / c["log_sd"]\n'
            '    print(f"{c[\'key\']}: start {c[\'start\']:.3g}, fitted {c[\'fitted\']:.4g} {c[\'unit\']} '
            'x/: {c[\'uncertainty_factor\']:.3f}; truth {truth[c[\'key\']]:.3g} ({off:+.2f} sigma)")\n'
            'print(f"cost {r[\'cost_start\']:.2f} -> {r[\'cost\']:.3f}, chi2/dof {r[\'chi2_per_dof\']:.3f}, '
            'every target within its error: {r[\'all_within_error\']}")'),
        new_code_cell(
            'sets = {"start (T4.1-3D)": {c["key"]: f"{c[\'start\']!r} {c[\'unit\']}" for c in r["coefficients"]},\n'
            '        "fitted": {c["key"]: f"{c[\'fitted\']!r} {c[\'unit\']}" for c in r["coefficients"]}}\n'
            'fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))\n'
            'a.errorbar(m["depth_nm"], m["force_pN"] * 1e-3, yerr=m["sigma_pN"] * 1e-3, fmt="ko", ms=3, label="measured")\n'
            'for label, s in sets.items():\n'
            '    run = erythro.indent(preset="T4.1-3D", n=482, depth_max="200nm", depth_step="10nm", no_shapes=True,\n'
            '                         set=s, verbose=False)\n'
            '    c = run.curves["curve"]\n'
            '    a.plot(c["depth_nm"], c["resultant_force_nN"], label=f"erythro, {label}")\n'
            'res = np.genfromtxt(work / "out" / "residuals.csv", delimiter=",", names=True)\n'
            'b.axhline(0, color="k", lw=0.5)\n'
            'b.plot(res["x"], res["residual"], "o-")\n'
            'a.set_xlabel("depth (nm)"); a.set_ylabel("force (nN)"); a.legend(fontsize=8)\n'
            'b.set_xlabel("depth (nm)"); b.set_ylabel("(model - measured) / sigma"); b.set_title("residuals at the fit")\n'
            'fig.tight_layout()\n'
            'fig.savefig(os.path.join(out, "measured_curve.png"), dpi=110)'),
    ],
}


def main() -> None:
    for name, cells in NOTEBOOKS.items():
        nb = new_notebook(cells=cells)
        nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
        nb.metadata["language_info"] = {"name": "python"}
        nbformat.write(nb, str(HERE / f"{name}.ipynb"))
        print("wrote", HERE / f"{name}.ipynb")


if __name__ == "__main__":
    main()
