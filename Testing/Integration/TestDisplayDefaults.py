"""The display defaults of the plugin's outputs (XML hints + the arrays the filters make active)
and the one label colour table shared by the polycube.colors module, the preset file and the
render script."""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from polycube_test_support import check  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True)
parser.add_argument("--output", required=True)
parser.add_argument("--source", required=True, help="the checkout")
args = parser.parse_args()

from paraview.simple import (GetActiveViewOrCreate, GetColorTransferFunction, LoadPlugin,  # noqa: E402
                             OpenDataFile, OutputPort, Show)
from polycube import colors  # noqa: E402

LoadPlugin(args.plugin, remote=False, ns=globals())
reader = OpenDataFile(os.path.join(args.data, "fandisk.obj"))
labeling = PolycubeInitialLabeling(Input=reader)  # noqa: F821
classifier = PolycubeCornerClassifier(Input=labeling)  # noqa: F821
view = GetActiveViewOrCreate("RenderView")
expected = [(labeling, 0, "Surface", "CELLS", "PolycubeLabel"),
            (classifier, 0, "Surface", "CELLS", "ChartId"),
            (classifier, 1, "Wireframe", "CELLS", "LoopResidual"),
            (classifier, 2, "Point Gaussian", "POINTS", "CornerType")]
for proxy, port, representation, association, array in expected:
    display = Show(OutputPort(proxy, port), view)
    got = display.SMProxy.GetProperty("Representation").GetElement(0)
    check(got == representation and list(display.ColorArrayName) == [association, array],
          "%s port %d shows as %s coloured by %s (got %s, %s)"
          % (proxy.GetXMLName(), port, representation, array, got, list(display.ColorArrayName)))

# Without the preset ParaView uses its default continuous map; with it, the label table.
check(GetColorTransferFunction("PolycubeLabel").InterpretValuesAsCategories == 0, "no label table before")
colors.use_label_colors()
lut = GetColorTransferFunction("ChartId")  # any array created now is unaffected
check(lut.InterpretValuesAsCategories == 0, "other arrays keep ParaView's default map")
# A new session's PolycubeLabel map (the existing one is kept by ParaView) gets the table.
from paraview.simple import ResetSession  # noqa: E402
ResetSession()
lut = GetColorTransferFunction("PolycubeLabel")
flat = [c for color in colors.LABEL_COLORS for c in color]
check(lut.InterpretValuesAsCategories == 1 and list(lut.IndexedColors) == flat
      and list(lut.Annotations)[1::2] == colors.LABEL_NAMES,
      "after use_label_colors() PolycubeLabel maps to the six label colours +X..-Z")

preset = json.load(open(os.path.join(args.source, "Documentation", "PolycubeLabelColors.json")))
check(preset == colors.label_preset(), "Documentation/PolycubeLabelColors.json is the polycube.colors preset")
sys.path.insert(0, os.path.join(args.source, "scripts"))
import render  # noqa: E402
check([tuple(c) for c in render.LABEL_COLORS] == colors.LABEL_COLORS and render.LABEL_NAMES == colors.LABEL_NAMES,
      "scripts/render.py uses the same label table")
print("all checks passed")
