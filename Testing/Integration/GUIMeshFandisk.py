"""Runs inside the ParaView GUI (paraview --script=GUIMeshFandisk.py): what the README tells a new
user to do, meshing fandisk.obj with the plugin's default settings: load the plugin, open the
model, apply Polycube Initial Labeling › Polycube Label Optimizer › Polycube Deformation › Polycube
Hex Extraction, show the hexes, save a screenshot and quit.

Results go to a status file (the GUI's Python output goes to its own shell); the exit status is 0
only when every step succeeded. Inputs from the environment (set by TestGUIScreenshot.py):
POLYCUBE_PLUGIN, POLYCUBE_DATA, POLYCUBE_SCREENSHOT, POLYCUBE_STATUS.
"""
import os
import traceback

status = open(os.environ["POLYCUBE_STATUS"], "w")
code = 1
try:
    from paraview import servermanager
    from paraview.simple import (GetActiveViewOrCreate, Hide, LoadPlugin, OpenDataFile, OutputPort, Render,
                                 ResetCamera, SaveScreenshot, Show)

    LoadPlugin(os.environ["POLYCUBE_PLUGIN"], remote=False, ns=globals())
    status.write("plugin loaded\n")
    reader = OpenDataFile(os.path.join(os.environ["POLYCUBE_DATA"], "fandisk.obj"))
    labeling = PolycubeInitialLabeling(Input=reader)  # noqa: F821 -- defined by LoadPlugin
    optimizer = PolycubeLabelOptimizer(Input=labeling)  # noqa: F821
    deformation = PolycubeDeformation(Input=optimizer)  # noqa: F821
    hexes = PolycubeHexExtraction(Input=OutputPort(deformation, 0))  # noqa: F821
    view = GetActiveViewOrCreate("RenderView")
    display = Show(hexes, view)
    Hide(reader, view)
    status.write("display: %s %s\n" % (display.SMProxy.GetProperty("Representation").GetElement(0),
                                       display.ColorArrayName[1]))
    mesh = servermanager.Fetch(hexes)
    fields = mesh.GetFieldData()

    def field(name):
        array = fields.GetArray(name)
        return array.GetValue(0) if array is not None else float("nan")

    status.write("hexes %d cells, field NumberOfHexes %d, min scaled Jacobian %.4f, mean %.4f, inverted %d, "
                 "Hausdorff %.4f\n" % (mesh.GetNumberOfCells(), field("NumberOfHexes"), field("MinScaledJacobian"),
                                       field("MeanScaledJacobian"), field("InvertedHexes"),
                                       field("RelativeHausdorffDistance")))
    if mesh.GetNumberOfCells() < 1000 or mesh.GetCellData().GetArray("ScaledJacobian") is None:
        raise RuntimeError("no hex mesh with ScaledJacobian came out of the GUI pipeline")
    view.CameraPosition = [-1.0, 0.8, 1.6]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    ResetCamera(view)
    Render(view)
    SaveScreenshot(os.environ["POLYCUBE_SCREENSHOT"], view, ImageResolution=[800, 600])
    status.write("screenshot saved\n")
    code = 0
except Exception:
    status.write("FAILED in the GUI:\n" + traceback.format_exc())
finally:
    status.close()
    os._exit(code)
