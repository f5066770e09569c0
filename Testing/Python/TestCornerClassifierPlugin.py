"""Drives Polycube Corner Classifier through paraview.simple: three outputs, validity fields."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from polycube_test_support import check, load_plugin, parse_arguments

from paraview import servermanager
from paraview.simple import OpenDataFile

args = parse_arguments()
load_plugin(args.plugin, globals())

labeled = PolycubeInitialLabeling(Input=OpenDataFile(os.path.join(args.data, "mambo_B0.obj")))
classifier = PolycubeCornerClassifier(Input=labeled)
check(classifier.LabelArrayName == "PolycubeLabel" and classifier.GeneralValence == 0, "default properties")
classifier.UpdatePipeline()

surface = servermanager.Fetch(classifier, idx=0)
fields = surface.GetFieldData()


def field(name):
    return fields.GetArray(name).GetValue(0)


check(field("EnhancedValid") == 1 and field("ValidityEnergy") == 0, "mambo_B0 graph-cut labeling is valid")
check(field("nV3") - field("nV5") - 2 * field("nV6") == 8 - 8 * field("Genus"), "Gauss-Bonnet count holds")
check(surface.GetCellData().GetArray("ChartId") is not None, "ChartId cell array present")
for name in ("CornerType", "CornerConnectivity", "TurningPoint"):
    check(surface.GetPointData().GetArray(name) is not None, name + " point array present")

loops = servermanager.Fetch(classifier, idx=1)
check(loops.GetNumberOfCells() == field("NumberOfLoops"), "one polyline per boundary loop (%d)" % loops.GetNumberOfCells())
residual = loops.GetCellData().GetArray("LoopResidual")
check(residual is not None and residual.GetRange() == (0.0, 0.0), "every loop residual is zero")
corners = servermanager.Fetch(classifier, idx=2)
check(corners.GetNumberOfPoints() == field("NumberOfCorners"), "one point per corner (%d)" % corners.GetNumberOfPoints())

# An unlabeled surface: the classifier fails and its outputs stay empty.
unlabeled = PolycubeCornerClassifier(Input=OpenDataFile(os.path.join(args.data, "fandisk.obj")))
unlabeled.UpdatePipeline()
check(servermanager.Fetch(unlabeled, idx=0).GetNumberOfCells() == 0, "unlabeled input rejected")
print("all checks passed")
