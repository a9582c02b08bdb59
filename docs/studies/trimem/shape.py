"""Shape analysis used for both codes: reduced volume, principal extents,
centre thickness vs max thickness.  Usage: shape.py FILE (.off or trimem .cpt.h5)"""
import sys, json, numpy as np

def load(fn):
    if fn.endswith(".h5"):
        import h5py
        with h5py.File(fn, "r") as f:
            return np.array(f["points"]), np.array(f["cells"])
    with open(fn) as f:
        toks = [l for l in f.read().split("\n") if l.strip() and not l.startswith("#")]
    assert toks[0].strip().startswith("OFF")
    nv, nf = map(int, toks[1].split()[:2])
    x = np.array([list(map(float, l.split()[:3])) for l in toks[2:2+nv]])
    c = np.array([list(map(int, l.split()[1:4])) for l in toks[2+nv:2+nv+nf]])
    return x, c

def analyse(x, c):
    a, b, d = x[c[:,0]], x[c[:,1]], x[c[:,2]]
    A = 0.5*np.linalg.norm(np.cross(b-a, d-a), axis=1).sum()
    V = abs(np.einsum("ij,ij->i", a, np.cross(b, d)).sum()/6)
    v = V / (4*np.pi/3*(A/(4*np.pi))**1.5)
    y = x - x.mean(0)
    w, U = np.linalg.eigh(np.cov(y.T))        # ascending variance
    p = y @ U                                  # p[:,0] = thinnest axis
    ext = p.max(0) - p.min(0)
    z = p[:,0]; r = np.hypot(p[:,1], p[:,2])
    R = r.max(); D = 2*R
    bins = np.linspace(0, R, 21)
    th = []
    for i in range(20):
        s = (r >= bins[i]) & (r < bins[i+1]) if i < 19 else (r >= bins[i])
        th.append(z[s].max()-z[s].min() if s.sum() > 1 else np.nan)
    th = np.array(th)
    centre = np.nan
    s = r < 0.1*R
    if s.sum() > 1: centre = z[s].max() - z[s].min()
    tmax = np.nanmax(th)
    disc = bool(centre < 0.8*tmax and D/tmax > 2.0)
    return dict(area=A, volume=V, reduced_volume=v, extents_sorted=sorted(ext.tolist()),
                diameter=D, max_thickness=tmax, centre_thickness=centre,
                centre_over_max=centre/tmax,
                shape=("discocyte (biconcave)" if disc else
                       ("oblate/disc-like, not biconcave" if D/tmax > 1.3 else "near-isotropic / not a disc")))

if __name__ == "__main__":
    x, c = load(sys.argv[1])
    print(json.dumps(analyse(x, c), indent=1))
