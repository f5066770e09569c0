"""Loads the Polycube plugin in pvpython and labels fandisk.obj through paraview.simple."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from polycube_test_support import check, load_plugin, parse_arguments

from paraview import servermanager
from paraview.simple import Clean, OpenDataFile

args = parse_arguments()
load_plugin(args.plugin, globals())
check("PolycubeInitialLabeling" in globals(), "the plugin defines PolycubeInitialLabeling")

reader = OpenDataFile(os.path.join(args.data, "fandisk.obj"))
labeling = PolycubeInitialLabeling(Input=reader)
check(labeling.Method == "Graph Cut" and abs(labeling.Fidelity - 3.0) < 1e-12 and abs(labeling.Compactness - 1.0) < 1e-12,
      "default properties: Graph Cut, fidelity 3, compactness 1")
labeling.UpdatePipeline()
surface = servermanager.Fetch(labeling)
labels = surface.GetCellData().GetArray("PolycubeLabel")
check(labels is not None and labels.GetNumberOfTuples() == 12946, "12946 triangles labeled")
low, high = labels.GetRange()
check(0 <= low and high <= 5, "labels in 0..5 (got %g..%g)" % (low, high))
charts = surface.GetFieldData().GetArray("NumberOfCharts").GetValue(0)
check(6 <= charts <= 22, "fandisk graph cut has %d charts" % charts)

baseline = PolycubeInitialLabeling(Input=reader, Method="Closest Axis")
baseline.UpdatePipeline()
baseline_charts = servermanager.Fetch(baseline).GetFieldData().GetArray("NumberOfCharts").GetValue(0)
check(charts <= baseline_charts, "graph cut charts %d <= closest axis charts %d" % (charts, baseline_charts))

# spot.obj has texture seams: VTK's reader splits vertices there. The filter names the defect;
# after Clean merges the coincident points the surface is closed and labels.
spot = OpenDataFile(os.path.join(args.data, "spot.obj"))
unwelded = PolycubeInitialLabeling(Input=spot)
unwelded.UpdatePipeline()
check(servermanager.Fetch(unwelded).GetNumberOfCells() == 0, "unwelded spot.obj is rejected (empty output)")
welded = PolycubeInitialLabeling(Input=Clean(Input=spot, Tolerance=0.0))
welded.UpdatePipeline()
check(servermanager.Fetch(welded).GetNumberOfCells() == 5856, "spot.obj after Clean: 5856 triangles labeled")

# A defective model yields an empty output, not a crash.
bad = PolycubeInitialLabeling(Input=OpenDataFile(os.path.join(args.data, "bad", "woody_open.obj")))
bad.UpdatePipeline()
check(servermanager.Fetch(bad).GetNumberOfCells() == 0, "open surface rejected with an empty output")
print("all checks passed")
