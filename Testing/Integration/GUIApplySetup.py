"""Runs inside the ParaView GUI before GUIApplyPipeline.xml plays its clicks (paraview
--script=GUIApplySetup.py --test-script=GUIApplyPipeline.xml --exit): loads the plugin, opens
Data/fandisk.obj and makes it the active source, then records, every time the render view draws,
what it shows -- each visible representation (pipeline object, output port, colour array,
whether its colour legend is visible, whether its colour map is categorical) and the views that
exist -- as one line per change in the status file. TestGUIApply.py reads the lines.

Inputs from the environment: POLYCUBE_PLUGIN, POLYCUBE_DATA, POLYCUBE_STATUS.
"""
import os
import traceback

status_path = os.environ["POLYCUBE_STATUS"]
with open(status_path, "w") as status:
    try:
        from paraview.simple import (GetActiveViewOrCreate, GetDisplayProperties, GetSources, GetViews,
                                     LoadPlugin, OpenDataFile, SetActiveSource, Show)

        LoadPlugin(os.environ["POLYCUBE_PLUGIN"], remote=False, ns=globals())
        reader = OpenDataFile(os.path.join(os.environ["POLYCUBE_DATA"], "fandisk.obj"))
        view = GetActiveViewOrCreate("RenderView")
        Show(reader, view)
        SetActiveSource(reader)
        names = {}
        last = [None]

        def describe():
            shown = []
            for (name, _), proxy in GetSources().items():
                for port in range(proxy.GetNumberOfOutputPorts()):
                    display = GetDisplayProperties(proxy[port] if proxy.GetNumberOfOutputPorts() > 1 else proxy, view)
                    if display is None or not display.Visibility:
                        continue
                    array = display.ColorArrayName[1]
                    legend = bool(array) and display.LookupTable is not None and \
                        display.IsScalarBarVisible(view)
                    categorical = display.LookupTable is not None and display.LookupTable.InterpretValuesAsCategories
                    shown.append("%s:%d:%s:%s:%s" % (proxy.GetXMLName(), port, array or "-",
                                                     "legend" if legend else "nolegend",
                                                     "categorical" if categorical else "continuous"))
            views = sorted(v.GetXMLName() for v in GetViews())
            return "visible %s views %s" % (sorted(shown), views)

        def record(*_):
            try:
                line = describe()
            except Exception:
                line = "describe failed: " + traceback.format_exc().replace("\n", " | ")
            if line != last[0]:
                last[0] = line
                with open(status_path, "a") as f:
                    f.write(line + "\n")

        view.GetRenderWindow().AddObserver("EndEvent", record)
        status.write("setup done\n")
    except Exception:
        status.write("FAILED in the GUI:\n" + traceback.format_exc())
