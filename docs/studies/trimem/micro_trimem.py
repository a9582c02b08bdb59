"""Per-call cost of trimem's C++ energy and gradient and of the per-iteration
callback work (update_repulsion) on the 2562-vertex sphere, single thread."""
import time, configparser, sys
from trimem.mc.config import read_config
from trimem.mc.util import setup_energy_manager
conf = read_config(sys.argv[1])
estore, mesh = setup_energy_manager(conf)
def t(f, n=200):
    t0 = time.process_time()
    for _ in range(n): f()
    return (time.process_time() - t0) / n * 1e3
print(f"energy   {t(lambda: estore.energy(mesh.trimesh)):.3f} ms CPU/call")
print(f"gradient {t(lambda: estore.gradient(mesh.trimesh)):.3f} ms CPU/call")
print(f"update_repulsion {t(lambda: estore.update_repulsion(mesh.trimesh)):.3f} ms CPU/call")
