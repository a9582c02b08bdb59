"""Collect results of runs/* into runs/results.json and a markdown table."""
import json, re, glob, os, sys
sys.path.insert(0, "/work/trimem-bench")
import numpy as np
from shape import analyse, load

def tv(fn):
    t = open(fn).read()
    g = lambda k: float(re.search(re.escape(k) + r":\s*([0-9.]+)", t).group(1))
    w = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", t).group(1).split(":")
    wall = sum(float(x) * 60**i for i, x in enumerate(reversed(w)))
    return g("User time (seconds)"), g("System time (seconds)"), wall, g("Maximum resident set size (kbytes)")

def read_vtp(fn):
    """Minimal reader for erythro's ascii VTK PolyData (Points + Polys)."""
    import xml.etree.ElementTree as ET
    root = ET.parse(fn).getroot()
    pts = root.find(".//Points/DataArray")
    x = np.array(pts.text.split(), float).reshape(-1, 3)
    conn = [a for a in root.findall(".//Polys/DataArray") if a.get("Name") == "connectivity"][0]
    c = np.array(conn.text.split(), int).reshape(-1, 3)
    return x, c

loads = {}
for l in open("runs/loads.txt"):
    m = re.match(r"(\S+) (start|end).*load average: ([0-9.]+), ([0-9.]+), ([0-9.]+)", l)
    if m: loads.setdefault(m.group(1), {})[m.group(2)] = m.group(3)
rows = []
for d in sorted(glob.glob("runs/*/")):
    tag = os.path.basename(d.rstrip("/"))
    if not os.path.exists(d + "time.txt"): continue
    try: u, s, wall, rss = tv(d + "time.txt")
    except Exception: continue
    r = dict(tag=tag, user=u, sys=s, cpu=u + s, wall=wall, rss_MB=rss / 1024, load=loads.get(tag, {}))
    if tag.startswith("trimem"):
        out = open(d + "stdout.txt").read()
        m = re.search(r"Minimization finished at iteration (\d+)\n(.*)\n", out)
        r["iterations"] = int(m.group(1)) if m else None
        r["message"] = m.group(2).strip() if m else "not finished (killed?)"
        r["converged"] = bool(m and "CONVERGENCE" in m.group(2))
        h5 = glob.glob(d + "*.cpt.p0.h5")
        if h5:
            r["shape"] = analyse(*load(h5[0]))
    else:
        sm = json.load(open(d + "out/summary.json"))
        r.update(iterations=sm["iterations"], converged=sm["converged"], termination=sm["termination"],
                 minimizer=sm["minimizer"], erythro_wall_s=sm["wall_s"], coarse_levels=sm.get("coarse_levels"),
                 reduced_volume=sm["reduced_volume"], diameter_um=sm["diameter_um"],
                 thickness_max_um=sm["thickness_max_um"], thickness_min_um=sm["thickness_min_um"],
                 concavity=sm["concavity"], branch=sm["branch"])
        try:
            x, c = read_vtp(d + "out/shape.vtp")
            r["shape"] = analyse(x, c)
        except Exception as e:
            r["shape_error"] = repr(e)
    rows.append(r)
json.dump(rows, open("runs/results.json", "w"), indent=1)
for r in rows:
    sh = r.get("shape", {})
    print(f'{r["tag"]:26s} conv={r.get("converged")!s:5s} it={r.get("iterations")!s:6s} cpu={r["cpu"]:7.2f} wall={r["wall"]:7.2f} '
          f'v={sh.get("reduced_volume", float("nan")):.3f} D={sh.get("diameter", float("nan")):.2f} '
          f'tmax={sh.get("max_thickness", float("nan")):.2f} tc={sh.get("centre_thickness", float("nan")):.2f} {sh.get("shape","")} load={r["load"]}')
