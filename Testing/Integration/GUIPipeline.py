"""Runs inside the ParaView GUI (paraview --script=GUIPipeline.py): loads the plugin, applies the
labeling + corner classifier pipeline as a user would, checks that the labels show in the
plugin's six-colour table without any colour call (the plugin's auto-start sets it), saves a
screenshot and quits.

The GUI's Python output goes to its own shell, so results go to a status file; the exit status
is 0 only when every step succeeded. Inputs come from the environment (set by
TestGUIScreenshot.py): POLYCUBE_PLUGIN, POLYCUBE_DATA, POLYCUBE_SCREENSHOT, POLYCUBE_STATUS.
"""
import os
import traceback

status = open(os.environ["POLYCUBE_STATUS"], "w")
code = 1
try:
    from paraview.simple import (GetActiveViewOrCreate, Hide, LoadPlugin, OpenDataFile, OutputPort, Render,
                                 ResetCamera, SaveScreenshot, Show)
    from paraview.simple import GetColorTransferFunction
    from polycube.colors import LABEL_COLORS, LABEL_NAMES

    # No use_label_colors() here: the plugin's auto-start must give PolycubeLabel its table.
    LoadPlugin(os.environ["POLYCUBE_PLUGIN"], remote=False, ns=globals())
    status.write("plugin loaded\n")
    reader = OpenDataFile(os.path.join(os.environ["POLYCUBE_DATA"], "fandisk.obj"))
    labeling = PolycubeInitialLabeling(Input=reader)  # noqa: F821 -- defined by LoadPlugin
    classifier = PolycubeCornerClassifier(Input=labeling)  # noqa: F821
    view = GetActiveViewOrCreate("RenderView")
    surface = Show(labeling, view)
    Hide(reader, view)
    loops = Show(OutputPort(classifier, 1), view)
    corners = Show(OutputPort(classifier, 2), view)
    lut = GetColorTransferFunction("PolycubeLabel")
    if not (lut.InterpretValuesAsCategories == 1 and list(lut.Annotations)[1::2] == LABEL_NAMES
            and all(abs(a - b) < 1e-9 for a, b in zip(lut.IndexedColors, [c for rgb in LABEL_COLORS for c in rgb]))
            and len(lut.IndexedColors) == 18):
        raise RuntimeError("PolycubeLabel is not coloured by the plugin's label table: categorical %s, annotations %s"
                           % (lut.InterpretValuesAsCategories, list(lut.Annotations)))
    status.write("label colours: the six-colour table, set by the plugin\n")
    status.write("displays: " + ", ".join("%s %s" % (d.SMProxy.GetProperty("Representation").GetElement(0), d.ColorArrayName[1])
                                          for d in (surface, loops, corners)) + "\n")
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
    # paraview --script has no "quit when done"; leave the GUI at once, status files are closed.
    os._exit(code)
