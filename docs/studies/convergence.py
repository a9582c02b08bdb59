#!/usr/bin/env python3
"""Mesh-convergence analysis of erythro studies (docs/studies/convergence.md; issue 15, item 3).

    python3 docs/studies/convergence.py --out DIR [options] INPUT [INPUT ...]
    python3 docs/studies/convergence.py --self-test      # synthetic data with known answers

INPUT is an `erythro results STUDY.toml --csv FILE` export (FILE.csv) or a study file
(STUDY.toml: the script runs `$ERYTHRO results STUDY.toml --csv -` itself; ERYTHRO defaults to
build/release/erythro, or --erythro). For every headline quantity of the study's scenario and
every coefficient mode (and every other varied input, e.g. the morphology stage) it computes, over
the meshes N of the study:

  * the value at each N and the successive differences d_k = f_k - f_{k-1};
  * the observed order p from each three successive meshes: f(h) = f* + C h^p with
    h ~ (N - 2)^(-1/2) in 3D (geodesic spheres: a refinement halves every edge, r = 2 exactly) and
    h ~ 1/N in 2D (r = 2 per doubling); for equal ratios p = ln(|d_k| / |d_k+1|) / ln r, for
    unequal ratios (a failed mesh in between) the same model solved for p by bisection;
  * the Richardson-extrapolated value f* = f_fine + d_fine / (r^p - 1) and the fine-mesh GCI
    (1.25 |d_fine / f_fine| / (r^p - 1), Roache);
  * the smallest N from which this and every finer value lie within 2 % (--tolerance) of f*.

When the differences change sign ("oscillatory") or do not shrink ("not shrinking"), no order
is established and no extrapolated value or 2 % mesh is given. Counts (spicules) get no order:
the mesh from which they no longer change is reported instead.

Outputs in DIR: convergence.md (a Markdown section per study: a summary table, then a table per
quantity with the modes side by side), convergence.csv (every number, long format) and a figure
per study (value / extrapolated value against N, log N axis) as SVG and PNG (PNG through
librsvg + cairo via ctypes, as erythro itself makes its PNGs; skipped with a note if they are
missing). Standard library only.

Case status (from the export): `ok` values are used; `not_converged` (exit 3) values are shown
marked with a dagger and left out of the order and extrapolation unless --use-not-converged;
`diverged`, `refused`, `error`, `timeout` cases have no usable value and are shown as FAILED.
A mode (in:coefficients, "literal" when the key is absent) with no cases is reported as missing.
"""
import argparse
import csv
import ctypes
import ctypes.util
import io
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_curves import nice_ticks  # noqa: E402  (beside this file in docs/studies)

try:
    import tomllib  # Python >= 3.11
except ImportError:  # pragma: no cover
    tomllib = None

# ----------------------------------------------------------------------------------------------
# What is measured: per scenario, (summary path, short label, unit, kind). kind "count": integer
# (no order, "settled from N"); "value": Richardson. The paths are the dotted keys of summary.json
# as `erythro results --csv` exports them.
QUANTITIES = {
    "rest": [
        ("diameter_um", "D", "um", "value"),
        ("thickness_max_um", "t_max", "um", "value"),
        ("thickness_min_um", "t_centre", "um", "value"),
        ("evans_fung.rms_um", "Evans-Fung rms", "um", "value"),
    ],
    "indent": [
        ("force_100nm_nN", "F(100 nm)", "nN", "value"),
        ("force_200nm_nN", "F(200 nm)", "nN", "value"),
        ("hertz.hertz.E_kPa", "E Hertz", "kPa", "value"),
        ("hertz.dimitriadis.E_kPa", "E Dimitriadis", "kPa", "value"),
        ("height_um", "adhered height", "um", "value"),
    ],
    "stretch": [
        ("force_at_max_pN", "F(7 um)", "pN", "value"),
        ("axial_at_max_um", "axial D(7 um)", "um", "value"),
        ("transverse_at_max_um", "transverse D(7 um)", "um", "value"),
        ("contact_diameter_um", "contact diameter", "um", "value"),
    ],
    "shape": [
        ("morphology.spicules_detected", "spicules", "", "count"),
        ("morphology.spicule_tip_radius_um.mean", "tip radius (mean)", "um", "value"),
        ("morphology.spicule_height_um.mean", "spicule height (mean)", "um", "value"),
    ],
}
# Boolean summary numbers (exported 1/0) that qualify a value without invalidating it.
FLAGS = {
    "indent": [("slip.detected", "slip"), ("tip_through_membrane.detected", "tip through membrane")],
    "stretch": [("rest_found", None)],  # 0: no unloaded state with beads
}
TWO_D_PRESETS = {"T3.2", "T3.2-printed", "T4.1-2D", "T7.1-2D"}
MESH_INPUTS = {"in:n", "in:refine"}
MODE_COLUMNS = ["in:coefficients", "in:set.coefficients"]
NOT_CONVERGED = "not_converged"
FAILED = {"diverged", "refused", "error", "timeout"}
COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf", "#e377c2"]


def fnum(s):
    try:
        v = float(s)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def fmt(v, digits=5):
    if v is None:
        return "–"
    if v == 0:
        return "0"
    if abs(v) >= 1e5 or abs(v) < 1e-3:
        return f"{v:.{digits - 1}e}"
    return f"{v:.{digits}g}"


def fmt_p(p):
    if p is None:
        return "–"
    if math.isinf(p):
        return "∞"
    return f"{p:.2f}"


# ----------------------------------------------------------------------------------------------
# Input
def read_input(path, erythro):
    """(title, scenario or None, rows) from a CSV export or a study file."""
    if path.endswith(".toml"):
        if tomllib is None:
            sys.exit("reading a study file needs Python >= 3.11 (tomllib); export a CSV instead")
        with open(path, "rb") as f:
            spec = tomllib.load(f)
        study = spec.get("study", {})
        title = study.get("name", os.path.splitext(os.path.basename(path))[0])
        res = subprocess.run([erythro, "results", path, "--csv", "-"], capture_output=True, text=True)
        if res.returncode != 0 or not res.stdout.startswith("position"):
            sys.exit(f"{erythro} results {path} --csv - failed ({res.returncode}): {res.stderr.strip()}")
        return title, study.get("scenario"), list(csv.DictReader(io.StringIO(res.stdout)))
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return os.path.splitext(os.path.basename(path))[0], None, rows


def guess_scenario(rows):
    cols = set(rows[0].keys()) if rows else set()
    if "force_200nm_nN" in cols or any(c.startswith("hertz.") for c in cols):
        return "indent"
    if "force_at_max_pN" in cols:
        return "stretch"
    if "morphology.spicules_detected" in cols or "in:stage" in cols:
        return "shape"
    return "rest"


def guess_dim(rows):
    for r in rows:
        d = fnum(r.get("dim"))
        if d is not None:
            return int(d)
    for r in rows:
        if r.get("in:preset") in TWO_D_PRESETS:
            return 2
    return 3


def mesh_n(row, dim):
    """(N, from_inputs): the summary's particle count, or the one the inputs give."""
    n = fnum(row.get("n"))
    if n is not None:
        return int(n), False
    n0 = fnum(row.get("in:n"))
    if n0 is None:
        return None, True
    k = int(fnum(row.get("in:refine")) or 0)
    n0 = int(n0)
    for _ in range(k):
        n0 = 4 * n0 - 6 if dim == 3 else 2 * n0  # 3D: V + E = 4V - 6; 2D: one particle per link
    return n0, True


def mesh_h(n, dim):
    return (n - 2) ** -0.5 if dim == 3 else 1.0 / n


# ----------------------------------------------------------------------------------------------
# Convergence arithmetic
def solve_order(ratio, r_c, r_f):
    """p with r_f^p (r_c^p - 1) / (r_f^p - 1) = ratio (= |d_coarse / d_fine|), or None.

    r_c = h1/h2, r_f = h2/h3 (coarse -> medium -> fine). For r_c = r_f = r: p = ln(ratio)/ln r."""
    if abs(r_c - r_f) < 1e-9 * r_f:
        return math.log(ratio) / math.log(r_f) if ratio > 1 else None

    def g(p):
        return p * math.log(r_f) + math.log((r_c ** p - 1) / (r_f ** p - 1)) - math.log(ratio)

    lo, hi = 1e-6, 60.0
    if g(lo) >= 0 or g(hi) <= 0:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if g(mid) > 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def triple(pts):
    """Order and extrapolation from three (h, f) points, coarse to fine.

    Returns dict(p, ext, gci, note); p/ext None when no order is established."""
    (h1, f1), (h2, f2), (h3, f3) = pts
    d_c, d_f = f2 - f1, f3 - f2
    r_c, r_f = h1 / h2, h2 / h3
    if d_c == 0 and d_f == 0:
        return dict(p=None, ext=f3, gci=0.0, note="unchanged")
    if d_f == 0:
        return dict(p=math.inf, ext=f3, gci=0.0, note="difference vanished")
    if d_c == 0:
        return dict(p=None, ext=None, gci=None, note="not shrinking (0 then non-zero)")
    if d_c * d_f < 0:
        return dict(p=None, ext=None, gci=None, note="oscillatory")
    p = solve_order(abs(d_c / d_f), r_c, r_f)
    if p is None:
        return dict(p=None, ext=None, gci=None, note="not shrinking")
    denom = r_f ** p - 1
    ext = f3 + d_f / denom
    gci = 1.25 * abs(d_f / f3) / denom if f3 != 0 else None
    note = "" if 0.5 <= p <= 4.5 else "p outside 0.5-4.5: asymptotic range doubtful"
    if abs(ext) < 0.2 * abs(f3) or ext * f3 < 0:
        note = (note + "; " if note else "") + "extrapolates to ~0 or past it: the quantity vanishes as h -> 0"
    return dict(p=p, ext=ext, gci=gci, note=note)


def analyse_series(points, kind, tol):
    """points: list of dict(n, h, value, usable, ...) sorted by n. Adds d, p, ext per point and
    returns the headline dict."""
    use = [q for q in points if q["usable"] and q["value"] is not None]
    for q in points:
        q["d"] = q["p"] = q["ext"] = q["d_from"] = None
        q["note"] = ""
    for i in range(1, len(use)):
        use[i]["d"] = use[i]["value"] - use[i - 1]["value"]
    head = dict(n_fine=None, fine=None, p=None, ext=None, gci=None, within=None, note="", spread=None, nuse=len(use),
                within_finest=None)
    if not use:
        head["note"] = "no usable value"
        return head
    head["n_fine"], head["fine"] = use[-1]["n"], use[-1]["value"]
    wf = None
    for q in reversed(use):
        if use[-1]["value"] == 0 or abs(q["value"] - use[-1]["value"]) > tol * abs(use[-1]["value"]):
            break
        wf = q["n"]
    head["within_finest"] = wf if len(use) > 1 else None
    last = [q["value"] for q in use[-3:]]
    mean = sum(last) / len(last)
    if len(last) >= 2 and mean != 0:
        head["spread"] = (max(last) - min(last)) / abs(mean)  # of the finest (up to) three values
    for i in range(1, len(use)):  # a difference across a mesh that is not used
        k = points.index(use[i])
        if points[k - 1] is not use[i - 1]:
            use[i]["d_from"] = use[i - 1]["n"]
    if kind == "count":
        fine = use[-1]["value"]
        settled = use[-1]["n"]
        for q in reversed(use):
            if q["value"] != fine:
                break
            settled = q["n"]
        if len(use) < 2:
            head["note"] = "one usable mesh"
        elif settled == use[-1]["n"]:
            head["note"] = "not settled: changes at the finest mesh"
        else:
            head["within"] = settled
            head["note"] = f"count, no order: unchanged from N = {settled}"
        return head
    for i in range(2, len(use)):
        t = triple([(use[j]["h"], use[j]["value"]) for j in (i - 2, i - 1, i)])
        use[i]["p"], use[i]["ext"], use[i]["note"] = t["p"], t["ext"], t["note"]
        if i == len(use) - 1:
            head.update(p=t["p"], ext=t["ext"], gci=t["gci"], note=t["note"])
    if len(use) < 3:
        head["note"] = f"{len(use)} usable mesh(es): an order needs 3"
        return head
    if head["ext"] is None:
        return head
    ext = head["ext"]
    within = None
    if ext == 0 or abs(use[-1]["value"] - ext) > tol * abs(ext):
        head["within"] = None
        return head
    for q in reversed(use):
        if ext == 0 or abs(q["value"] - ext) > tol * abs(ext):
            break
        within = q["n"]
    head["within"] = within
    return head


# ----------------------------------------------------------------------------------------------
# One study
class Study:
    def __init__(self, path, erythro, modes, mode_column, use_not_converged, tol):
        self.path = path
        self.title, scen, rows = read_input(path, erythro)
        self.rows = rows
        self.scenario = scen or guess_scenario(rows)
        self.dim = guess_dim(rows)
        cols = list(rows[0].keys()) if rows else []
        self.mode_col = mode_column or next((c for c in MODE_COLUMNS if c in cols), None)
        # Inputs other than the mesh and the mode that vary: they split the series (e.g. stage).
        self.split = [c for c in cols if c.startswith("in:") and c not in MESH_INPUTS and c != self.mode_col
                      and len({r.get(c, "") for r in rows}) > 1]
        self.expected_modes = modes
        self.tol = tol
        self.quantities = QUANTITIES[self.scenario]
        self.status = {}
        self.series = {}  # (split values tuple, mode) -> list of case dicts
        for r in rows:
            st = r.get("status", "")
            self.status[st] = self.status.get(st, 0) + 1
            mode = (r.get(self.mode_col) or "literal") if self.mode_col else "literal"
            if mode == "false":
                mode = "literal"
            key = (tuple(r.get(c, "") for c in self.split), mode)
            n, from_inputs = mesh_n(r, self.dim)
            flags = []
            for col, label in FLAGS.get(self.scenario, []):
                v = fnum(r.get(col))
                if col == "rest_found":
                    if v == 0:
                        flags.append("no rest with beads")
                elif v:
                    flags.append(label)
            usable = st == "ok" or (st == NOT_CONVERGED and use_not_converged)
            case = dict(n=n, h=mesh_h(n, self.dim) if n else None, status=st, usable=usable and n is not None,
                        n_from_inputs=from_inputs, flags=flags, wall=fnum(r.get("wall_s")),
                        message=r.get("message", ""), row=r, label=r.get("label", ""))
            self.series.setdefault(key, []).append(case)
        for cases in self.series.values():
            cases.sort(key=lambda c: (c["n"] is None, c["n"] or 0))
        self.modes_present = sorted({m for (_, m) in self.series}, key=self.mode_order)
        self.modes_missing = [m for m in self.expected_modes if m not in self.modes_present]
        self.splits = sorted({s for (s, _) in self.series})
        self.results = {}  # (split, mode, path) -> (points, head)
        for (split, mode), cases in self.series.items():
            for path, _, _, kind in self.quantities:
                pts = []
                for c in cases:
                    v = fnum(c["row"].get(path)) if c["status"] not in FAILED else None
                    pts.append(dict(c, value=v, usable=c["usable"] and v is not None))
                head = analyse_series(pts, kind, tol)
                self.results[(split, mode, path)] = (pts, head)

    def mode_order(self, m):
        return (self.expected_modes.index(m) if m in self.expected_modes else len(self.expected_modes), m)

    def split_label(self, split):
        if not self.split:
            return ""
        return ", ".join(f"{c[3:]} = {v}" for c, v in zip(self.split, split))

    def presets(self):
        return sorted({r.get("in:preset", "") for r in self.rows} - {""})

    # -- Markdown ---------------------------------------------------------------------------
    def cell(self, q):
        """A value cell with its marks."""
        if q["status"] in FAILED:
            return f"FAILED ({q['status']})"
        if q["value"] is None:
            return "–"
        s = fmt(q["value"])
        if q["status"] == NOT_CONVERGED:
            s += " †"
        if q["flags"]:
            s += " ⚑"
        return s

    def markdown(self):
        out = []
        dims = f"{self.dim}D"
        out.append(f"## {self.title} — `{self.scenario}`, {dims}, preset {', '.join(self.presets()) or '?'}\n")
        st = ", ".join(f"{k} {v}" for k, v in sorted(self.status.items()))
        out.append(f"Source: `{self.path}`. Cases: {len(self.rows)} ({st}). "
                   f"Mesh size: h ∝ {'(N − 2)^(−1/2)' if self.dim == 3 else '1/N'}. "
                   f"Modes present: {', '.join(self.modes_present) or 'none'}"
                   + (f"; **missing: {', '.join(self.modes_missing)}** (no cases in this export)" if self.modes_missing else "")
                   + ".\n")
        if not self.rows:
            return "\n".join(out)
        out.append("Summary (finest usable mesh; p, Richardson value and GCI from the finest three usable meshes; "
                   f"'within {self.tol:.0%}': smallest N from which every value is within {self.tol:.0%} of the "
                   "Richardson value; spread: (max − min)/|mean| of the finest three usable values, a noise level where no order "
                   "is established; 'within 2% of finest': the same test against the finest value — weaker, it says nothing of "
                   "the error of the finest mesh, and is no substitute where no order is established):\n")
        out.append("| quantity | unit | " + ("series | " if self.split else "") +
                   "mode | N fine | value at N fine | spread | p | Richardson | GCI fine | within {0:.0%} from N | within {0:.0%} of finest from N | note |".format(self.tol))
        out.append("|---|---|" + ("---|" if self.split else "") + "---|---|---|---|---|---|---|---|---|---|")
        for path, label, unit, kind in self.quantities:
            for split in self.splits:
                for mode in self.modes_present + self.modes_missing:
                    sp = ("| " + self.split_label(split) + " ") if self.split else ""
                    if mode in self.modes_missing:
                        out.append(f"| {label} | {unit} {sp}| {mode} | – | – | – | – | – | – | – | – | not run (mode missing) |")
                        continue
                    if (split, mode, path) not in self.results:
                        out.append(f"| {label} | {unit} {sp}| {mode} | – | – | – | – | – | – | – | – | no cases |")
                        continue
                    _, h = self.results[(split, mode, path)]
                    if kind == "count":
                        within = str(h["within"]) if h["within"] else ("needs 2 usable meshes" if h["nuse"] < 2 else "not settled")
                    elif h["fine"] is None:
                        within = "–"
                    elif h["nuse"] < 3:
                        within = "needs 3 usable meshes"
                    elif h["ext"] is None:
                        within = "order not established"
                    else:
                        within = str(h["within"]) if h["within"] else "not reached"
                    gci = f"{h['gci']:.2%}" if h["gci"] is not None else "–"
                    spread = f"{h['spread']:.2%}" if h["spread"] is not None else "–"
                    wf = str(h["within_finest"]) if h["within_finest"] else "–"
                    out.append(f"| {label} | {unit} {sp}| {mode} | {h['n_fine'] or '–'} | {fmt(h['fine'])} | {spread} | {fmt_p(h['p'])} | "
                               f"{fmt(h['ext'])} | {gci} | {within} | {wf} | {h['note']} |")
        out.append("")
        for path, label, unit, kind in self.quantities:
            for split in self.splits:
                sl = self.split_label(split)
                out.append(f"### {label} (`{path}`{', ' + unit if unit else ''}){' — ' + sl if sl else ''}\n")
                modes = [m for m in self.modes_present if (split, m, path) in self.results]
                ns = sorted({q["n"] for m in modes for q in self.results[(split, m, path)][0] if q["n"] is not None})
                hdr = "| N |"
                sep = "|---:|"
                for m in modes:
                    hdr += f" {m} | Δ | p | Richardson |" if kind == "value" else f" {m} | Δ |"
                    sep += "---:|---:|---:|---:|" if kind == "value" else "---:|---:|"
                hdr += " wall (s) |"
                sep += "---:|"
                out.append(hdr)
                out.append(sep)
                for n in ns:
                    line = f"| {n} |"
                    walls = []
                    for m in modes:
                        pts, _ = self.results[(split, m, path)]
                        q = next((q for q in pts if q["n"] == n), None)
                        if q is None:
                            line += " – | | | |" if kind == "value" else " – | |"
                            continue
                        d = fmt(q["d"], 3) if q["d"] is not None else ""
                        if d and q.get("d_from"):
                            d += f" (from {q['d_from']})"
                        if kind == "value":
                            p = fmt_p(q["p"]) if q["p"] is not None else (f"n.e. ({q['note']})" if q["note"] and q["ext"] is None else "")
                            ext = fmt(q["ext"]) if q["ext"] is not None else ""
                            line += f" {self.cell(q)} | {d} | {p} | {ext} |"
                        else:
                            line += f" {self.cell(q)} | {d} |"
                        if q["wall"] is not None:
                            walls.append(f"{q['wall']:.1f}")
                    line += f" {' / '.join(walls)} |"
                    out.append(line)
                out.append("")
        notes = ["† not converged (exit 3): shown, left out of Δ, p and the extrapolation"
                 " (unless --use-not-converged)", "FAILED: diverged, refused, error or timeout: no value",
                 "⚑ flagged (indent: slip or tip through the membrane, the fits stop before it; stretch: no rest with beads)",
                 "n.e.: order not established at the triple ending at this N (differences oscillate or do not shrink)",
                 "Δ (from N'): difference to the previous usable mesh N' when a mesh in between is not used",
                 "wall: each mode's case wall time (s), in the order of the columns"]
        n_in = sum(1 for cs in self.series.values() for c in cs if c["n_from_inputs"] and c["n"] is not None)
        if n_in:
            notes.append(f"{n_in} case(s) without a summary: N computed from n and refine")
        out.append("Marks: " + "; ".join(notes) + ".\n")
        return "\n".join(out)

    def csv_rows(self):
        for (split, mode, path), (pts, head) in sorted(self.results.items(), key=lambda kv: str(kv[0])):
            for q in pts:
                yield dict(study=self.title, scenario=self.scenario, dim=self.dim, series=self.split_label(split),
                           mode=mode, quantity=path, N=q["n"], status=q["status"], usable=int(q["usable"]),
                           value=q["value"], diff=q["d"], p=q["p"], richardson=q["ext"], note=q["note"],
                           flags=";".join(q["flags"]), wall_s=q["wall"])
            yield dict(study=self.title, scenario=self.scenario, dim=self.dim, series=self.split_label(split),
                       mode=mode, quantity=path, N="headline", status="", usable="", value=head["fine"], diff="",
                       p=head["p"], richardson=head["ext"], note=head["note"],
                       flags=f"gci={head['gci']}" if head["gci"] is not None else "",
                       wall_s=f"within_from_N={head['within']};within_finest_from_N={head['within_finest']}")

    # -- Figure -----------------------------------------------------------------------------
    def svg(self):
        qs = self.quantities
        cols = min(3, len(qs))
        rows = (len(qs) + cols - 1) // cols
        PW, PH, ML, MR, MT, MB = 330, 250, 62, 12, 28, 42
        series = [(s, m) for s in self.splits for m in self.modes_present]
        LEG = 18 * ((len(series) + 1) // 2) + 54
        W, H = cols * PW, rows * PH + 36 + LEG
        o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="11">',
             f'<rect width="{W}" height="{H}" fill="white"/>',
             f'<text x="{W / 2}" y="20" text-anchor="middle" font-size="14">{esc(self.title)}: {self.scenario} {self.dim}D, '
             f'value / extrapolated value against N</text>']
        all_n = [q["n"] for (pts, _) in self.results.values() for q in pts if q["n"]]
        if not all_n:
            o.append(f'<text x="20" y="60">no cases</text></svg>')
            return "\n".join(o)
        lx0, lx1 = math.log10(min(all_n)) - 0.08, math.log10(max(all_n)) + 0.08
        for k, (path, label, unit, kind) in enumerate(qs):
            px, py = (k % cols) * PW, 36 + (k // cols) * PH
            x0, x1, y0, y1 = px + ML, px + PW - MR, py + MT, py + PH - MB
            lines = []
            ys = [0.98, 1.02]
            for si, (s, m) in enumerate(series):
                if (s, m, path) not in self.results:
                    continue
                pts, head = self.results[(s, m, path)]
                ref, dashed = head["ext"], False
                if ref is None or ref == 0:
                    ref, dashed = head["fine"], True
                if ref is None or ref == 0:
                    continue
                xy = [(q["n"], q["value"] / ref, q["usable"]) for q in pts if q["n"] and q["value"] is not None]
                ys += [y for _, y, _ in xy]
                lines.append((si, xy, dashed))
            ya, yb = min(ys), max(ys)
            pad = 0.06 * (yb - ya or 0.02)
            ya, yb = ya - pad, yb + pad
            sx = lambda n: x0 + (math.log10(n) - lx0) / (lx1 - lx0) * (x1 - x0)
            sy = lambda y: y1 - (y - ya) / (yb - ya) * (y1 - y0)
            o.append(f'<rect x="{x0}" y="{sy(1.02):.1f}" width="{x1 - x0}" height="{sy(0.98) - sy(1.02):.1f}" fill="#e8f4e8"/>')
            o.append(f'<line x1="{x0}" y1="{sy(1):.1f}" x2="{x1}" y2="{sy(1):.1f}" stroke="#8a8" stroke-dasharray="3,3"/>')
            o.append(f'<rect x="{x0}" y="{y0}" width="{x1 - x0}" height="{y1 - y0}" fill="none" stroke="#333"/>')
            o.append(f'<text x="{(x0 + x1) / 2}" y="{y0 - 8}" text-anchor="middle" font-size="12">{esc(label)}'
                     f'{" (" + unit + ")" if unit else ""}</text>')
            for n in sorted(set(all_n)):
                o.append(f'<line x1="{sx(n):.1f}" y1="{y1}" x2="{sx(n):.1f}" y2="{y1 + 4}" stroke="#333"/>'
                         f'<text x="{sx(n):.1f}" y="{y1 + 15}" text-anchor="middle" font-size="9">{n}</text>')
            o.append(f'<text x="{(x0 + x1) / 2}" y="{y1 + 30}" text-anchor="middle">N (log)</text>')
            for t in ticks(ya, yb):
                o.append(f'<line x1="{x0 - 4}" y1="{sy(t):.1f}" x2="{x0}" y2="{sy(t):.1f}" stroke="#333"/>'
                         f'<text x="{x0 - 6}" y="{sy(t) + 3:.1f}" text-anchor="end" font-size="9">{t:g}</text>')
            for si, xy, dashed in lines:
                c = COLOURS[si % len(COLOURS)]
                good = [(sx(n), sy(y)) for n, y, u in xy if u]
                if len(good) > 1:
                    dash = ' stroke-dasharray="6,3"' if dashed else ""
                    o.append(f'<polyline fill="none" stroke="{c}" stroke-width="1.6"{dash} points="'
                             + " ".join(f"{a:.1f},{b:.1f}" for a, b in good) + '"/>')
                for n, y, u in xy:
                    fill = c if u else "white"
                    o.append(f'<circle cx="{sx(n):.1f}" cy="{sy(y):.1f}" r="3.2" fill="{fill}" stroke="{c}" stroke-width="1.4"/>')
        ly = 36 + rows * PH + 10
        for si, (s, m) in enumerate(series):
            c = COLOURS[si % len(COLOURS)]
            x, y = 20 + (si % 2) * (W / 2), ly + 18 * (si // 2)
            name = m + (" — " + self.split_label(s) if self.split else "")
            o.append(f'<line x1="{x}" y1="{y}" x2="{x + 24}" y2="{y}" stroke="{c}" stroke-width="2"/>'
                     f'<circle cx="{x + 12}" cy="{y}" r="3.2" fill="{c}"/>'
                     f'<text x="{x + 30}" y="{y + 4}">{esc(name)}</text>')
        y = ly + 18 * ((len(series) + 1) // 2) + 6
        o.append(f'<text x="20" y="{y}" font-size="10">Each value divided by its series\' Richardson value (solid line); '
                 'dashed line: no order established, divided by the finest usable value instead.</text>')
        o.append(f'<text x="20" y="{y + 14}" font-size="10">Open circles: not used (not converged); '
                 f'green band: within ±{self.tol:.0%}. Missing modes: {esc(", ".join(self.modes_missing) or "none")}.</text>')
        o.append("</svg>")
        return "\n".join(o)


def esc(s):
    return str(s).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def ticks(lo, hi, n=5):
    # plot_curves.nice_ticks (the same rule for every study figure), rounded for the labels
    return [round(t, 10) for t in nice_ticks(lo, hi, n)]


# ----------------------------------------------------------------------------------------------
# PNG through librsvg + cairo (the libraries erythro links for its own PNGs)
def svg_to_png(svg_path, png_path, scale=1.5):
    try:
        rsvg = ctypes.CDLL(ctypes.util.find_library("rsvg-2") or "librsvg-2.so.2")
        cairo = ctypes.CDLL(ctypes.util.find_library("cairo") or "libcairo.so.2")
    except OSError as e:
        return f"no PNG ({e}): librsvg/cairo not found"

    class Dim(ctypes.Structure):
        _fields_ = [("width", ctypes.c_int), ("height", ctypes.c_int), ("em", ctypes.c_double), ("ex", ctypes.c_double)]

    rsvg.rsvg_handle_new_from_file.restype = ctypes.c_void_p
    rsvg.rsvg_handle_new_from_file.argtypes = [ctypes.c_char_p, ctypes.c_void_p]
    rsvg.rsvg_handle_get_dimensions.argtypes = [ctypes.c_void_p, ctypes.POINTER(Dim)]
    rsvg.rsvg_handle_render_cairo.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
    cairo.cairo_image_surface_create.restype = ctypes.c_void_p
    cairo.cairo_image_surface_create.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_int]
    cairo.cairo_create.restype = ctypes.c_void_p
    cairo.cairo_create.argtypes = [ctypes.c_void_p]
    cairo.cairo_scale.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double]
    cairo.cairo_surface_write_to_png.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
    cairo.cairo_destroy.argtypes = [ctypes.c_void_p]
    cairo.cairo_surface_destroy.argtypes = [ctypes.c_void_p]
    handle = rsvg.rsvg_handle_new_from_file(os.fsencode(svg_path), None)
    if not handle:
        return "no PNG: librsvg could not read the SVG"
    d = Dim()
    rsvg.rsvg_handle_get_dimensions(handle, ctypes.byref(d))
    surface = cairo.cairo_image_surface_create(0, int(d.width * scale), int(d.height * scale))  # ARGB32
    cr = cairo.cairo_create(surface)
    cairo.cairo_scale(cr, scale, scale)
    rsvg.rsvg_handle_render_cairo(handle, cr)
    tmp = png_path + ".tmp"
    status = cairo.cairo_surface_write_to_png(surface, os.fsencode(tmp))
    cairo.cairo_destroy(cr)
    cairo.cairo_surface_destroy(surface)
    if status != 0:
        return f"no PNG: cairo status {status}"
    os.replace(tmp, png_path)
    return None


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        f.write(text)
    os.replace(tmp, path)


def self_test():
    """Synthetic exports with known answers: an h^2 law (p = 2, f* exact), an oscillating series,
    a timeout, a not-converged case, a missing mode, counts split by stage."""
    import tempfile
    d = tempfile.mkdtemp(prefix="convergence-selftest-")
    ns = [482, 1922, 7682, 30722]
    cols = ["position", "hash", "status", "exit_code", "label", "in:coefficients", "in:n", "in:preset", "in:refine",
            "dim", "n", "diameter_um", "thickness_max_um", "thickness_min_um", "evans_fung.rms_um", "wall_s", "worker", "message"]
    lines = [",".join(cols)]
    for k, n in enumerate(ns):
        h2 = 1.0 / (n - 2)
        lit = [8.0 + 30 * h2, 2.0 - 10 * h2, 1.0 + 5 * h2, 0.1 + (0.001 if k % 2 else -0.001)]
        lines.append(",".join(map(str, [k, f"a{k}", "ok", 0, f"refine={k}", "literal", 482, "T3.3", k, 3, n] + lit + [1.0, "w", ""])))
        st = "timeout" if n == 30722 else ("not_converged" if n == 1922 else "ok")
        vals = ["", "", "", ""] if st == "timeout" else [8.0 + 30 * h2 * (-1) ** k, 2.0, 1.0, 0.1]
        dim_n = ["", ""] if st == "timeout" else [3, n]
        lines.append(",".join(map(str, [k + 4, f"b{k}", st, 3 if st != "ok" else 0, f"refine={k}", "moduli", 482, "T3.3", k]
                                  + dim_n + vals + [1.0, "w", ""])))
    f1 = os.path.join(d, "rest.csv")
    write_atomic(f1, "\n".join(lines) + "\n")
    s = Study(f1, "erythro", ["literal", "moduli", "other"], None, False, 0.02)
    _, h = s.results[((), "literal", "diameter_um")]
    assert abs(h["p"] - 2) < 1e-6 and abs(h["ext"] - 8.0) < 1e-9, h
    assert h["within"] == 482, h  # 8 + 30/480 = 8.0625: within 2 % from the coarsest mesh
    _, h = s.results[((), "literal", "thickness_max_um")]
    assert abs(h["p"] - 2) < 1e-6 and abs(h["ext"] - 2.0) < 1e-9, h
    _, h = s.results[((), "literal", "evans_fung.rms_um")]
    assert h["p"] is None and h["ext"] is None and h["note"] == "oscillatory", h
    pts, h = s.results[((), "moduli", "diameter_um")]
    assert [q["status"] for q in pts] == ["ok", "not_converged", "ok", "timeout"], pts
    assert pts[3]["n"] == 30722 and pts[3]["n_from_inputs"] and not pts[3]["usable"]
    assert h["nuse"] == 2 and h["ext"] is None and pts[2]["d_from"] == 482, h
    _, h = s.results[((), "moduli", "thickness_max_um")]
    assert h["within"] is None and h["ext"] is None
    assert s.modes_missing == ["other"]
    md = s.markdown()
    assert "FAILED (timeout)" in md and "†" in md and "not run (mode missing)" in md
    # unequal ratios (a failed mesh in between): f = 1 + h^2 at N 482, 1922, 30722
    hs = [(n - 2) ** -0.5 for n in (482, 1922, 30722)]
    t = triple([(x, 1 + x * x) for x in hs])
    assert abs(t["p"] - 2) < 1e-6 and abs(t["ext"] - 1) < 1e-9, t
    # counts split by stage, no mode column (literal)
    cols = ["position", "hash", "status", "exit_code", "label", "in:n", "in:preset", "in:refine", "in:stage", "dim", "n",
            "morphology.spicules_detected", "morphology.spicule_tip_radius_um.mean", "morphology.spicule_height_um.mean",
            "wall_s", "worker", "message"]
    lines = [",".join(cols)]
    for st_i, stage in enumerate(["echinocyte-I", "echinocyte-II"]):
        for k, n in enumerate(ns[1:]):
            cnt = [12, 12, 12][k] if st_i == 0 else [18, 17, 17][k]
            lines.append(",".join(map(str, [k, f"c{st_i}{k}", "ok", 0, "x", 1922, "T7.1-3D", k, stage, 3, n, cnt,
                                            0.5 + 1.0 / n ** 0.5, 0.3, 1.0, "w", ""])))
    f2 = os.path.join(d, "shape.csv")
    write_atomic(f2, "\n".join(lines) + "\n")
    s = Study(f2, "erythro", ["literal", "moduli"], None, False, 0.02)
    assert s.scenario == "shape" and s.split == ["in:stage"], (s.scenario, s.split)
    _, h = s.results[(("echinocyte-I",), "literal", "morphology.spicules_detected")]
    assert h["within"] == 1922, h
    _, h = s.results[(("echinocyte-II",), "literal", "morphology.spicules_detected")]
    assert h["within"] == 7682, h
    _, h = s.results[(("echinocyte-I",), "literal", "morphology.spicule_tip_radius_um.mean")]
    assert abs(h["p"] - 1) < 1e-3 and abs(h["ext"] - 0.5) < 1e-3, h
    s.markdown(), s.svg()
    print(f"self-test passed ({d})")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("inputs", nargs="+", help="CSV exports of `erythro results STUDY.toml --csv FILE`, or STUDY.toml")
    ap.add_argument("--out", required=True, help="folder for convergence.md, convergence.csv and the figures")
    ap.add_argument("--erythro", default=os.environ.get("ERYTHRO", "build/release/erythro"),
                    help="erythro binary for STUDY.toml inputs (default $ERYTHRO or build/release/erythro)")
    ap.add_argument("--modes", default="literal,moduli", help="the coefficient modes expected (default literal,moduli)")
    ap.add_argument("--mode-column", default=None,
                    help="CSV column of the mode (default: in:coefficients or in:set.coefficients; absent: literal)")
    ap.add_argument("--tolerance", type=float, default=0.02, help="relative band about the Richardson value (default 0.02)")
    ap.add_argument("--use-not-converged", action="store_true", help="use not_converged cases' values too")
    ap.add_argument("--title", default="Mesh convergence", help="heading of convergence.md")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    modes = [m for m in a.modes.split(",") if m]
    md = [f"# {a.title}\n", f"Generated by `docs/studies/convergence.py` from: "
          + ", ".join(f"`{p}`" for p in a.inputs) + ".\n"]
    rows = []
    for path in a.inputs:
        s = Study(path, a.erythro, modes, a.mode_column, a.use_not_converged, a.tolerance)
        md.append(s.markdown())
        rows += list(s.csv_rows())
        stem = "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in s.title)
        svg_path = os.path.join(a.out, stem + ".svg")
        write_atomic(svg_path, s.svg())
        why = svg_to_png(svg_path, os.path.join(a.out, stem + ".png"))
        md.append(f"![{s.title}]({stem}.svg)\n" + (f"\n({why})\n" if why else ""))
        print(f"{path}: {s.scenario} {s.dim}D, {len(s.rows)} cases, modes {s.modes_present}"
              + (f", missing {s.modes_missing}" if s.modes_missing else "") + f" -> {svg_path}"
              + (f" ({why})" if why else ""), file=sys.stderr)
    write_atomic(os.path.join(a.out, "convergence.md"), "\n".join(md))
    buf = io.StringIO()
    fields = ["study", "scenario", "dim", "series", "mode", "quantity", "N", "status", "usable", "value", "diff", "p",
              "richardson", "note", "flags", "wall_s"]
    w = csv.DictWriter(buf, fieldnames=fields)
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if r.get(k) is None else (repr(r[k]) if isinstance(r[k], float) else r[k])) for k in fields})
    write_atomic(os.path.join(a.out, "convergence.csv"), buf.getvalue())
    print(os.path.join(a.out, "convergence.md"))


if __name__ == "__main__":
    main()
