"""Starts the ParaView GUI under a virtual X server with a GUI script, then checks that it exited in
time and what it reported and rendered: with --checks labels (GUIPipeline.py) the labeled model in
the label colours; with --checks hexes (GUIMeshFandisk.py) the hex mesh of the whole pipeline
coloured by ScaledJacobian."""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from polycube_test_support import check  # noqa: E402

GUI_TIMEOUT = 240  # seconds for the GUI to start, run the pipeline and quit


def dominant_fractions(path):
    """Fraction of pixels that differ from the background (the corner pixel), and among those the
    fractions whose red, green or blue channel clearly dominates."""
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    pixels = image.GetPointData().GetScalars()
    components = pixels.GetNumberOfComponents()
    count = pixels.GetNumberOfTuples()
    background = [pixels.GetComponent(0, k) for k in range(3)]
    foreground = 0
    dominant = [0, 0, 0]
    for i in range(count):
        rgb = [pixels.GetComponent(i, k) for k in range(3)]
        if max(abs(rgb[k] - background[k]) for k in range(3)) <= 8:
            continue
        foreground += 1
        for k in range(3):
            others = [rgb[j] for j in range(3) if j != k]
            if rgb[k] > max(others) + 25:
                dominant[k] += 1
    del components
    return foreground / float(count), [d / float(max(foreground, 1)) for d in dominant]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--paraview", required=True)
    parser.add_argument("--xvfb-run", required=True)
    parser.add_argument("--gui-script", required=True)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--output", required=True)
    parser.add_argument("--pythonpath", required=True, help="folder holding the polycube Python package")
    parser.add_argument("--checks", choices=("labels", "hexes", "state"), default="labels")
    parser.add_argument("--state", help="the state file GUILoadState.py loads (--checks state)")
    args = parser.parse_args()

    screenshot = os.path.join(args.output, {"labels": "gui_screenshot.png", "hexes": "gui_hexes.png",
                                            "state": "gui_state.png"}[args.checks])
    status_path = os.path.join(args.output, {"labels": "gui_status.txt", "hexes": "gui_hexes_status.txt",
                                             "state": "gui_state_status.txt"}[args.checks])
    for path in (screenshot, status_path):
        if os.path.exists(path):
            os.remove(path)
    env = dict(os.environ, POLYCUBE_PLUGIN=args.plugin, POLYCUBE_DATA=args.data, POLYCUBE_SCREENSHOT=screenshot,
               POLYCUBE_STATUS=status_path, POLYCUBE_STATE=args.state or "",
               PYTHONPATH=os.pathsep.join(p for p in (args.pythonpath, os.environ.get("PYTHONPATH")) if p))
    command = [args.xvfb_run, "-a", "-s", "-screen 0 1280x1024x24", args.paraview, "--dr",
               "--script=" + args.gui_script]
    # A second try only when the GUI never reached the script (no status file): a virtual X
    # server that failed to start, as xvfb-run -a can when another one starts at the same moment.
    for attempt in (1, 2):
        # start_new_session: on timeout the whole group (xvfb-run, Xvfb, paraview) is killed.
        process = subprocess.Popen(command, env=env, start_new_session=True,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        try:
            output, _ = process.communicate(timeout=GUI_TIMEOUT)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, 9)
            process.communicate()
            check(False, "the GUI finished within %d s" % GUI_TIMEOUT)
        if os.path.exists(status_path) or attempt == 2:
            break
        print("the GUI did not start (exit %d), trying once more:\n%s" % (process.returncode, output[-1500:]))
    status = open(status_path).read() if os.path.exists(status_path) else "(no status file)\n"
    print("GUI status:\n" + status)
    check(process.returncode == 0, "the GUI ran the pipeline and exited with 0 (got %d)\n%s"
          % (process.returncode, output[-3000:]))
    if args.checks == "hexes":
        check("display: Surface With Edges ScaledJacobian" in status,
              "GUI display default: hexes as Surface With Edges coloured by ScaledJacobian")
    elif args.checks == "state":
        check("'RenderView'" in status, "the state's render view is in a layout")
    else:
        check("Surface PolycubeLabel" in status and "Wireframe LoopResidual" in status and "CornerType" in status,
              "GUI display defaults: labels coloured by PolycubeLabel, loops by LoopResidual, corners by CornerType")
    check(os.path.exists(screenshot) and os.path.getsize(screenshot) > 0, "screenshot written: " + screenshot)
    covered, dominant = dominant_fractions(screenshot)
    check(covered > 0.05, "the model covers %.1f%% of the screenshot" % (100 * covered))
    if args.checks == "hexes":
        print("all checks passed")
        return
    # The label table has red (+/-X), green (+/-Y) and blue (+/-Z) hues; ParaView's default map
    # (blue-white-red) has no green, so green pixels show the label colours were applied.
    check(min(dominant) > 0.02, "red, green and blue label colours visible (%.1f%%, %.1f%%, %.1f%% of the model)"
          % tuple(100 * d for d in dominant))
    print("all checks passed")


if __name__ == "__main__":
    main()
