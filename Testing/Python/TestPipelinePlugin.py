"""The whole pipeline through the plugin proxies in pvpython: labeling, optimiser (with its run
table), deformation (both outputs) and hex extraction, on mambo_B0."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from polycube_test_support import check, load_plugin, parse_arguments

from paraview import servermanager
from paraview.simple import OpenDataFile, OutputPort

args = parse_arguments()
load_plugin(args.plugin, globals())


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    return array.GetValue(0) if array is not None else None


labeling = PolycubeInitialLabeling(Input=OpenDataFile(os.path.join(args.data, "mambo_B0.obj")))
optimizer = PolycubeLabelOptimizer(Input=labeling)
check(optimizer.ValidityMode == "Enhanced (validity theorem)" and optimizer.Seed == 1, "optimizer defaults")
optimizer.UpdatePipeline()
optimized = servermanager.Fetch(optimizer, idx=0)
check(field(optimized, "OptimizerValid") == 1 and field(optimized, "ValidityEnergy") == 0, "optimised labeling is valid")
table = servermanager.Fetch(optimizer, idx=1)
check(table.GetNumberOfRows() >= 1 and table.GetColumnByName("ValidityEnergy") is not None,
      "run table with %d rows" % table.GetNumberOfRows())

deformation = PolycubeDeformation(Input=optimizer)
check(abs(deformation.EdgeLengthFactor - 2.5) < 1e-12, "deformation default edge length factor 2.5")
deformation.UpdatePipeline()
tets = servermanager.Fetch(deformation, idx=0)
check(tets.GetNumberOfCells() > 1000, "%d tets" % tets.GetNumberOfCells())
check(field(tets, "InvertedTets") == 0, "no inverted tet")
check(field(tets, "PlanarityError") < 1e-9, "charts planar (error %g)" % field(tets, "PlanarityError"))
check(tets.GetPointData().GetArray("PolycubeCoordinates") is not None, "PolycubeCoordinates present")
polycube_surface = servermanager.Fetch(deformation, idx=1)
check(polycube_surface.GetNumberOfCells() == optimized.GetNumberOfCells(), "polycube surface has every triangle")

hexes = PolycubeHexExtraction(Input=OutputPort(deformation, 0), TargetHexCount=1500)
check(hexes.PaddingMode == "Automatic", "hex extraction default padding mode Automatic")
check(abs(hexes.SecondPaddingThickness - 0.4) < 1e-12, "hex extraction default second padding thickness 0.4")
hexes.UpdatePipeline()
mesh = servermanager.Fetch(hexes)
check(field(mesh, "Padded") in (0, 1), "field Padded present")
# The kept layer's thickness: one of the two automatic padding builds, or 0 without a layer.
check(field(mesh, "PaddingThickness") in ((0.3, 0.4) if field(mesh, "Padded") == 1 else (0.0,)),
      "field PaddingThickness %s matches Padded %s" % (field(mesh, "PaddingThickness"), field(mesh, "Padded")))
check(mesh.GetNumberOfCells() > 500, "%d hexes" % mesh.GetNumberOfCells())
check(mesh.GetCellData().GetArray("ScaledJacobian") is not None, "ScaledJacobian cell array")
check(field(mesh, "InvertedHexes") == 0 and field(mesh, "MinScaledJacobian") > 0,
      "no inverted hex (min scaled Jacobian %.3f, mean %.3f)" % (field(mesh, "MinScaledJacobian"),
                                                                 field(mesh, "MeanScaledJacobian")))
check(field(mesh, "RelativeHausdorffDistance") < 0.01,
      "Hausdorff %.3f%% of the diagonal" % (100 * field(mesh, "RelativeHausdorffDistance")))
deviation = mesh.GetCellData().GetArray("SurfaceDeviation")
check(deviation is not None and abs(deviation.GetRange()[1] - field(mesh, "HausdorffDistance")) <= 1e-12,
      "cell array SurfaceDeviation, its maximum the Hausdorff distance")
# Where the Hausdorff distance is attained: on the hex boundary or on the input surface, so within
# the hex mesh's bounds grown by that distance.
where = mesh.GetFieldData().GetArray("HausdorffPoint")
check(where is not None and where.GetNumberOfComponents() == 3, "field HausdorffPoint (3 components)")
bounds, reach = mesh.GetBounds(), field(mesh, "HausdorffDistance") + 1e-9
check(all(bounds[2 * k] - reach <= where.GetComponent(0, k) <= bounds[2 * k + 1] + reach for k in range(3)),
      "HausdorffPoint %s near the mesh" % (where.GetTuple3(0),))
check(field(mesh, "HausdorffCertified") == 1 and field(mesh, "RelativeHausdorffUncertainty") <= 1e-4 + 1e-12,
      "Hausdorff distance certified to 1e-4 of the diagonal (%g)" % field(mesh, "RelativeHausdorffUncertainty"))
check(field(mesh, "InversionRepairSweeps") is not None and field(mesh, "InversionRepairSweeps") >= 0, "field InversionRepairSweeps present")
check(field(mesh, "CornerPassMoves") is not None and 0 <= field(mesh, "MovedCorners") <= field(mesh, "CornerPassMoves"),
      "fields CornerPassMoves, MovedCorners present and consistent")
print("all checks passed")
