"""Renders the documentation pictures of every pipeline stage and writes the ParaView state.

    pvpython scripts/pictures.py --plugin PolycubePlugin.so --data Data --images Documentation/images \
        [--model fandisk.obj] [--stages labels,corners]
    pvpython scripts/pictures.py --plugin PolycubePlugin.so --data Data --state Documentation/polycube_pipeline.pvsm

Stages: labels, corners, loops (graph-cut labeling), polycube (deformation output 1, optimised
labels) and hexes (hex mesh by scaled Jacobian); the last two run the whole pipeline with
defaults. Run through scripts/make-pictures.sh (xvfb-run, paths of the build). One picture per stage,
<model>_<stage>.png. To add a stage: write a function stage_<name>(pipeline, view) that shows
what the picture needs (creating its filter with pipeline.filter(...)), and add it to STAGES.
"""
import argparse
import os
import re

from paraview.simple import (AssignViewToLayout, ColorBy, CreateLayout, CreateView, Delete, GetColorTransferFunction,
                             GetScalarBar, Hide, LoadPlugin, OpenDataFile, OutputPort, Render, ResetCamera,
                             SaveScreenshot, SaveState, SetActiveView, Show)

from polycube.colors import apply_label_colors, use_label_colors

# CornerType values of the corner classifier: 3, 5, 6 for V3/V5/V6 corners, -1 unclassifiable.
CORNER_COLORS = {-1: ("error", (0.0, 0.0, 0.0)), 3: ("V3", (0.95, 0.75, 0.1)), 5: ("V5", (0.58, 0.2, 0.7)),
                 6: ("V6", (0.0, 0.6, 0.6))}


class Pipeline:
    """The model and the filters the stages use, each created once on first use."""

    def __init__(self, model_path):
        self.model_path = model_path
        self.proxies = {}

    def filter(self, name):
        if name not in self.proxies:
            if name == "reader":
                proxy = OpenDataFile(self.model_path)
            elif name == "labeling":
                proxy = PolycubeInitialLabeling(Input=self.filter("reader"))  # noqa: F821 -- plugin
            elif name == "classifier":
                proxy = PolycubeCornerClassifier(Input=self.filter("labeling"))  # noqa: F821
            elif name == "optimizer":
                proxy = PolycubeLabelOptimizer(Input=self.filter("labeling"))  # noqa: F821
            elif name == "deformation":
                proxy = PolycubeDeformation(Input=self.filter("optimizer"))  # noqa: F821
            elif name == "hexes":
                proxy = PolycubeHexExtraction(Input=OutputPort(self.filter("deformation"), 0))  # noqa: F821
            else:
                raise KeyError("unknown filter " + name)
            proxy.UpdatePipeline()
            self.proxies[name] = proxy
        return self.proxies[name]


def legend(display, view, array, title):
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(GetColorTransferFunction(array), view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = [0.1, 0.1, 0.1]
    bar.LabelColor = [0.1, 0.1, 0.1]


def show_labels(pipeline, view, opacity=1.0):
    display = Show(pipeline.filter("labeling"), view)
    ColorBy(display, ("CELLS", "PolycubeLabel"))
    apply_label_colors(GetColorTransferFunction("PolycubeLabel"))
    display.Opacity = opacity
    legend(display, view, "PolycubeLabel", "PolycubeLabel")
    return display


def stage_labels(pipeline, view):
    """Graph-cut labeling: each triangle coloured by its direction."""
    show_labels(pipeline, view)


def stage_corners(pipeline, view):
    """Corners of the labeling (V3/V5/V6) as spheres on the labeled surface."""
    show_labels(pipeline, view)
    corners = Show(OutputPort(pipeline.filter("classifier"), 2), view)
    corners.SetRepresentationType("Points")
    corners.RenderPointsAsSpheres = 1
    corners.PointSize = 14
    ColorBy(corners, ("POINTS", "CornerType"))
    lut = GetColorTransferFunction("CornerType")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = sum([[str(v), name] for v, (name, _) in sorted(CORNER_COLORS.items())], [])
    lut.IndexedColors = sum([list(color) for _, (_, color) in sorted(CORNER_COLORS.items())], [])
    legend(corners, view, "CornerType", "CornerType")


def stage_loops(pipeline, view):
    """Chart boundary loops as thick lines coloured by their residual (0: balanced), ParaView's diverging map."""
    show_labels(pipeline, view, opacity=0.35)
    loops = Show(OutputPort(pipeline.filter("classifier"), 1), view)
    loops.SetRepresentationType("Wireframe")
    loops.RenderLinesAsTubes = 1
    loops.LineWidth = 5
    ColorBy(loops, ("CELLS", "LoopResidual"))
    legend(loops, view, "LoopResidual", "LoopResidual")


def stage_polycube(pipeline, view):
    """The polycube: the deformation's second output (the boundary at its polycube coordinates),
    coloured by the optimised labels."""
    surface = Show(OutputPort(pipeline.filter("deformation"), 1), view)
    surface.SetRepresentationType("Surface With Edges")
    surface.EdgeColor = [0.25, 0.25, 0.25]
    ColorBy(surface, ("CELLS", "PolycubeLabel"))
    apply_label_colors(GetColorTransferFunction("PolycubeLabel"))
    legend(surface, view, "PolycubeLabel", "PolycubeLabel")


def stage_hexes(pipeline, view):
    """The hex mesh (default settings) coloured by Verdict's scaled Jacobian, 0 to 1."""
    hexes = Show(pipeline.filter("hexes"), view)
    hexes.SetRepresentationType("Surface With Edges")
    ColorBy(hexes, ("CELLS", "ScaledJacobian"))
    lut = GetColorTransferFunction("ScaledJacobian")
    lut.RescaleTransferFunction(0.0, 1.0)
    legend(hexes, view, "ScaledJacobian", "ScaledJacobian")


STAGES = [("labels", stage_labels), ("corners", stage_corners), ("loops", stage_loops),
          ("polycube", stage_polycube), ("hexes", stage_hexes)]


def new_view(size):
    view = CreateView("RenderView")
    SetActiveView(view)
    view.ViewSize = size
    view.OrientationAxesVisibility = 1
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    return view


def frame(view):
    view.CameraPosition = [-1.0, 0.8, 1.6]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    ResetCamera(view)
    Render(view)


def save_state(pipeline, path, data_dir, size):
    """The whole pipeline in one view, saved with the model's path relative to the checkout
    (Data/<model>) so that the state names no folder of this machine."""
    view = new_view(size)
    # The GUI shows only views that sit in a layout: without one the state opens on an empty tab.
    AssignViewToLayout(view=view, layout=CreateLayout("Polycube pipeline"), hint=0)
    show_labels(pipeline, view)
    stage_corners(pipeline, view)
    loops = Show(OutputPort(pipeline.filter("classifier"), 1), view)
    loops.LineWidth = 3
    frame(view)
    SaveState(path)
    checkout = os.path.dirname(os.path.abspath(data_dir))
    text = open(path).read()
    text = text.replace(checkout + os.sep, "")
    if re.search(re.escape(checkout), text):
        raise RuntimeError("state still names " + checkout)
    open(path, "w").write(text)
    print("wrote " + path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True, help="the checkout's Data folder")
    parser.add_argument("--images", help="output folder of the pictures")
    parser.add_argument("--state", help="instead of pictures, write the state of the whole pipeline here")
    parser.add_argument("--model", default="fandisk.obj", help="model in --data (default fandisk.obj)")
    parser.add_argument("--stages", default=",".join(name for name, _ in STAGES))
    parser.add_argument("--size", default="1200x900")
    args = parser.parse_args()

    LoadPlugin(args.plugin, remote=False, ns=globals())
    use_label_colors()
    size = [int(v) for v in args.size.split("x")]
    pipeline = Pipeline(os.path.join(args.data, args.model))
    if args.state:
        # A session of its own, so the state holds the pipeline view only.
        save_state(pipeline, args.state, args.data, size)
        return
    os.makedirs(args.images, exist_ok=True)
    stem = os.path.splitext(args.model)[0]
    wanted = args.stages.split(",")
    for name, stage in STAGES:
        if name not in wanted:
            continue
        view = new_view(size)
        stage(pipeline, view)
        frame(view)
        path = os.path.join(args.images, "%s_%s.png" % (stem, name))
        SaveScreenshot(path, view, ImageResolution=size)
        print("wrote " + path)
        for proxy in pipeline.proxies.values():
            for port in range(proxy.GetNumberOfOutputPorts()):
                Hide(OutputPort(proxy, port), view)
        Delete(view)


if __name__ == "__main__":
    main()
