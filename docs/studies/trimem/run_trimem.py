"""Run trimem's documented minimisation entry point (mc_app run --conf X),
i.e. trimem.mc.app.cli -> trimem.mc.util.run -> run_minim (scipy L-BFGS-B)."""
import sys
from trimem.mc.app import cli
sys.argv = ["mc_app", "run", "--conf", sys.argv[1]]
cli()
