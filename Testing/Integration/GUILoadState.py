"""Runs inside the ParaView GUI (paraview --script=GUILoadState.py): what File > Load State does
with Documentation/polycube_pipeline.pvsm and "search files under specified directory": loads
the plugin and the state, checks that the state's render view sits in a layout (the GUI shows
only views in a layout; without one the state opens on an empty tab), saves a screenshot of that
layout and quits.

Results go to a status file; the exit status is 0 only when every step succeeded. Inputs from the
environment (set by TestGUIScreenshot.py): POLYCUBE_PLUGIN, POLYCUBE_DATA, POLYCUBE_STATE,
POLYCUBE_SCREENSHOT, POLYCUBE_STATUS.
"""
import os
import traceback

status = open(os.environ["POLYCUBE_STATUS"], "w")
code = 1
try:
    from paraview.simple import GetLayouts, GetViewsInLayout, LoadPlugin, LoadState, SaveScreenshot

    LoadPlugin(os.environ["POLYCUBE_PLUGIN"], remote=False, ns=globals())
    status.write("plugin loaded\n")
    LoadState(os.environ["POLYCUBE_STATE"], data_directory=os.environ["POLYCUBE_DATA"],
              restrict_to_data_directory=True)
    layouts = list(GetLayouts().values())
    views = [view for layout in layouts for view in GetViewsInLayout(layout)]
    status.write("layouts: %d, views in them: %s\n" % (len(layouts), [v.GetXMLName() for v in views]))
    if not any(v.GetXMLName() == "RenderView" for v in views):
        raise RuntimeError("the state's render view is in no layout")
    layout = next(layout for layout in layouts if any(v.GetXMLName() == "RenderView" for v in GetViewsInLayout(layout)))
    SaveScreenshot(os.environ["POLYCUBE_SCREENSHOT"], layout, ImageResolution=[800, 600])
    status.write("screenshot saved\n")
    code = 0
except Exception:
    status.write("FAILED in the GUI:\n" + traceback.format_exc())
finally:
    status.close()
    os._exit(code)
