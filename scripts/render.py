"""Renders a Polycube result to PNG with pvpython.

    pvpython scripts/render.py [--plugin PolycubePlugin.so] INPUT OUTPUT.png [--array NAME]

Labeled surfaces are coloured by PolycubeLabel with the fixed six-colour table (with legend);
other arrays use ParaView's default map.
"""
import argparse

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar, LoadPlugin,
                             OpenDataFile, Render, ResetCamera, SaveScreenshot, Show)

# One colour per label, opposite directions in related hues: +X red, -X salmon, +Y green,
# -Y light green, +Z blue, -Z light blue.
LABEL_COLORS = [(0.84, 0.15, 0.16), (1.0, 0.6, 0.55), (0.17, 0.63, 0.17), (0.6, 0.87, 0.54),
                (0.12, 0.47, 0.71), (0.62, 0.79, 0.91)]
LABEL_NAMES = ["+X", "-X", "+Y", "-Y", "+Z", "-Z"]


def apply_label_colors(lut):
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = sum([[str(i), LABEL_NAMES[i]] for i in range(6)], [])
    lut.IndexedColors = sum([list(c) for c in LABEL_COLORS], [])


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--plugin", help="PolycubePlugin.so, to read outputs that need it")
    parser.add_argument("--array", default="PolycubeLabel")
    parser.add_argument("--size", default="1200x900")
    parser.add_argument("--edges", action="store_true", help="show cell edges (hex meshes)")
    args = parser.parse_args()
    if args.plugin:
        LoadPlugin(args.plugin, remote=False, ns=globals())

    data = OpenDataFile(args.input)
    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 1
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    display = Show(data, view)
    ColorBy(display, ("CELLS", args.array))
    lut = GetColorTransferFunction(args.array)
    if args.array == "PolycubeLabel":
        apply_label_colors(lut)
    elif args.array == "ScaledJacobian":
        # Quality on a fixed scale so that pictures of different meshes compare: 0 (bad) .. 1.
        lut.ApplyPreset("Turbo", True)
        lut.RescaleTransferFunction(0.0, 1.0)
        lut.AutomaticRescaleRangeMode = "Never"
    if args.edges:
        display.SetRepresentationType("Surface With Edges")
        display.EdgeColor = [0.15, 0.15, 0.15]
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = args.array
    bar.ComponentTitle = ""
    bar.TitleColor = [0.1, 0.1, 0.1]
    bar.LabelColor = [0.1, 0.1, 0.1]
    view.CameraPosition = [-1.0, 0.8, 1.6]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    ResetCamera(view)
    Render(view)
    width, height = (int(v) for v in args.size.split("x"))
    SaveScreenshot(args.output, view, ImageResolution=[width, height])
    print("wrote " + args.output)


if __name__ == "__main__":
    main()
