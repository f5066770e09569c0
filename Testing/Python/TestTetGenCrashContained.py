"""A TetGen crash leaves pvpython alive with an error: the deformation runs TetGen in a child
process, so when TetGen dies (as Debian's TetGen 1.5 does on its fatal errors, freeing its memory
twice) the filter fails with that reason and the session goes on; the same filter then maps the
surface once TetGen is left alone. The crash is injected (POLYCUBE_FAULT_INJECTION=tetgen-crash
makes TetGen's process abort), since no known input reaches TetGen's fatal errors past the
surface checks."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from polycube_test_support import check, load_plugin, parse_arguments

args = parse_arguments()
from paraview import servermanager  # noqa: E402
from paraview.simple import OpenDataFile  # noqa: E402

load_plugin(args.plugin, globals())
reader = OpenDataFile(os.path.join(args.data, "mambo_B0.obj"))
labeled = PolycubeInitialLabeling(Input=reader)  # noqa: F821 -- defined by LoadPlugin
deformation = PolycubeDeformation(Input=labeled)  # noqa: F821

os.environ["POLYCUBE_FAULT_INJECTION"] = "tetgen-crash"
deformation.UpdatePipeline()
crashed = servermanager.Fetch(deformation, idx=0)
check(crashed.GetNumberOfCells() == 0, "with TetGen's process dying the deformation has no output (%d cells)"
      % crashed.GetNumberOfCells())
print("ok: pvpython is still here after TetGen died")

del os.environ["POLYCUBE_FAULT_INJECTION"]
deformation.EdgeLengthFactor = 2.5000001  # a change, so that the filter runs again
deformation.UpdatePipeline()
mapped = servermanager.Fetch(deformation, idx=0)
check(mapped.GetNumberOfCells() > 10000, "then the same session maps the surface: %d tets" % mapped.GetNumberOfCells())
print("all checks passed")
