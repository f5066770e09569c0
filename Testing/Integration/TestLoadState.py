"""Loads Documentation/polycube_pipeline.pvsm in pvpython with the data folder search, as the GUI's
File > Load State does with "Search files under specified directory", and checks the pipeline."""
import argparse
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from polycube_test_support import check  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--state", required=True)
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True)
parser.add_argument("--output", required=True)
args = parser.parse_args()

text = open(args.state).read()
check("/tmp/" not in text and "/work/" not in text and "/home/" not in text and "/root/" not in text,
      "the state names no absolute folder of the machine that wrote it")

from paraview import servermanager  # noqa: E402
from paraview.simple import GetSources, LoadPlugin, LoadState  # noqa: E402

LoadPlugin(args.plugin, remote=False, ns=globals())
# A copy of the data elsewhere shows the search does not depend on where the checkout is.
data_copy = os.path.join(args.output, "state_data")
os.makedirs(data_copy, exist_ok=True)
shutil.copy(os.path.join(args.data, "fandisk.obj"), data_copy)
LoadState(args.state, data_directory=data_copy, restrict_to_data_directory=True)

names = sorted(name for name, _ in GetSources().keys())
check(len(names) == 3, "three pipeline objects in the state: %s" % names)
classifier = [proxy for proxy in GetSources().values() if proxy.GetXMLName() == "PolycubeCornerClassifier"]
labeling = [proxy for proxy in GetSources().values() if proxy.GetXMLName() == "PolycubeInitialLabeling"]
reader = [proxy for proxy in GetSources().values() if proxy.GetXMLName() not in
          ("PolycubeCornerClassifier", "PolycubeInitialLabeling")]
check(len(classifier) == 1 and len(labeling) == 1 and len(reader) == 1, "reader, labeling and classifier")
check(os.path.dirname(os.path.abspath(reader[0].FileName)) == os.path.abspath(data_copy),
      "the reader reads the searched copy (%s)" % reader[0].FileName)
classifier[0].UpdatePipeline()
surface = servermanager.Fetch(classifier[0], idx=0)
check(surface.GetNumberOfCells() == 12946 and surface.GetCellData().GetArray("PolycubeLabel") is not None,
      "the loaded pipeline labels fandisk's 12946 triangles")
check(servermanager.Fetch(classifier[0], idx=2).GetNumberOfPoints() > 0, "and finds its corners")
from paraview.simple import GetColorTransferFunction  # noqa: E402
lut = GetColorTransferFunction("PolycubeLabel")
check(lut.InterpretValuesAsCategories == 1 and len(lut.IndexedColors) == 18,
      "the state carries the six-colour categorical label table")
print("all checks passed")
