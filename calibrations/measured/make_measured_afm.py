"""Makes the synthetic "measured" AFM curve that calibrations/measured-afm.toml fits.

    PYTHONPATH=build/release/python python3 calibrations/measured/make_measured_afm.py

The truth: T4.1-3D (centre indentation, 5 um sphere) at N = 482 with k_B = 4.2e-15 J/rad (0.79x the
preset's 5.3e-15) and k_L = 2.5e-4 N/m (1.19x its 2.1e-4), run through erythro.indent with the
calibration loading's own flags. (Both the truth and the preset rest as biconcave discocytes; k_B
1.3x the preset's already rests as a triaxial convex body, whose indentation force changes by 10%
for a 1e-6 change of k_L: no set to fit to.) "Measured" at 15, 25, ..., 195 nm (between the calibration case's
depths 0, 10, ..., 200 nm, so the fit interpolates along the model's curve), in pN, with an error
sigma = 3% of the force + 20 pN per point and Gaussian noise of that sigma (numpy, seed 2026).
Writes measured_afm.csv (depth_nm, force_pN, sigma_pN) beside this script (or to the path given as
its argument) and prints the truth.
"""

import os
import sys

import numpy as np

import erythro

HERE = os.path.dirname(os.path.abspath(__file__))
TRUTH = {"k_B": "4.2e-15 J/rad", "k_L": "2.5e-4 N/m"}
SEED = 2026


def main() -> None:
    r = erythro.indent(preset="T4.1-3D", n=482, depth_max="200nm", depth_step="5nm", no_shapes=True,
                       set=TRUTH, verbose=False)
    assert r.converged, r.summary.get("converged")
    rest = r.summary["rest"]
    assert (rest["branch"], rest["concavity"]) == ("oblate-axisymmetric", "biconcave"), rest
    c = r.curves["curve"]
    depth_nm, force_pN = c["depth_nm"], c["resultant_force_nN"] * 1e3
    keep = np.isin(np.round(depth_nm).astype(int), np.arange(15, 200, 10))
    d, f = depth_nm[keep], force_pN[keep]
    sigma = 0.03 * f + 20.0
    noisy = f + np.random.default_rng(SEED).normal(0.0, sigma)
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "measured_afm.csv")
    with open(path + ".tmp", "w", encoding="utf-8") as out:
        out.write("depth_nm,force_pN,sigma_pN\n")
        for row in zip(d, noisy, sigma):
            out.write("%.1f,%.6g,%.4g\n" % row)
    os.replace(path + ".tmp", path)
    print(f"truth {TRUTH}; {len(d)} points {d[0]:.0f}-{d[-1]:.0f} nm; noise seed {SEED}; wrote {path}")
    print("noise-free force at 195 nm: %.2f pN, written %.2f pN" % (f[-1], noisy[-1]))


if __name__ == "__main__":
    main()
