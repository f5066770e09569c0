"""The GUI as a new user meets it: the ParaView GUI under a virtual X server opens fandisk.obj
(GUIApplySetup.py), then GUIApplyPipeline.xml clicks Filters > Polycube > each stage and Apply,
with every default. After each Apply the view must show the newest stage only (the earlier ones
hidden), with one colour legend, ids and labels in categorical colours, and no extra chart view.
"""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from polycube_test_support import check  # noqa: E402

GUI_TIMEOUT = 240

parser = argparse.ArgumentParser()
parser.add_argument("--paraview", required=True)
parser.add_argument("--xvfb-run", required=True)
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True)
parser.add_argument("--output", required=True)
args = parser.parse_args()

here = os.path.dirname(os.path.abspath(__file__))
status_path = os.path.join(args.output, "gui_apply_status.txt")
if os.path.exists(status_path):
    os.remove(status_path)
env = dict(os.environ, POLYCUBE_PLUGIN=args.plugin, POLYCUBE_DATA=args.data, POLYCUBE_STATUS=status_path)
command = [args.xvfb_run, "-a", "-s", "-screen 0 1280x1024x24", args.paraview, "--dr",
           "--script=" + os.path.join(here, "GUIApplySetup.py"),
           "--test-script=" + os.path.join(here, "GUIApplyPipeline.xml"), "--exit"]
for attempt in (1, 2):  # a second try only when the GUI never reached the script
    process = subprocess.Popen(command, env=env, start_new_session=True, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
    try:
        output, _ = process.communicate(timeout=GUI_TIMEOUT)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, 9)
        process.communicate()
        check(False, "the GUI finished within %d s" % GUI_TIMEOUT)
    if os.path.exists(status_path) or attempt == 2:
        break
print(output[-3000:])
status = open(status_path).read() if os.path.exists(status_path) else "(no status file)\n"
print("GUI status:\n" + status)
check(process.returncode == 0 and "Success =  true" in output, "the GUI played every click and exited with 0")
check("setup done" in status and "FAILED" not in status, "the set-up script ran")
states = [line for line in status.splitlines() if line.startswith("visible ")]


STAGES = ["PolycubeInitialLabeling", "PolycubeCornerClassifier", "PolycubeLabelOptimizer",
          "PolycubeDeformation", "PolycubeHexExtraction"]


def state_after(stage):
    """The view once `stage`'s Apply has settled: the last state that shows `stage` and no later
    stage. (A render can happen while the next stage's Apply is half done -- its outputs shown,
    its input not yet hidden -- so "the last state showing `stage`" would depend on timing.)"""
    later = STAGES[STAGES.index(stage) + 1:]
    found = [s for s in states if "'%s:" % stage in s and not any("'%s:" % l in s for l in later)]
    check(found, "the view showed %s" % stage)
    return found[-1]


expected = {
    "PolycubeInitialLabeling": ["PolycubeInitialLabeling:0:PolycubeLabel:legend:categorical"],
    "PolycubeCornerClassifier": ["PolycubeCornerClassifier:0:ChartId:nolegend:categorical",
                                 "PolycubeCornerClassifier:1:LoopResidual:nolegend:categorical",
                                 "PolycubeCornerClassifier:2:CornerType:legend:categorical"],
    "PolycubeLabelOptimizer": ["PolycubeLabelOptimizer:0:PolycubeLabel:legend:categorical"],
    "PolycubeDeformation": ["PolycubeDeformation:0:Stretch:legend:continuous"],
    "PolycubeHexExtraction": ["PolycubeHexExtraction:0:ScaledJacobian:legend:continuous"],
}
for stage, shown in expected.items():
    state = state_after(stage)
    check(state == "visible %s views ['RenderView']" % sorted(shown),
          "after %s's Apply the view shows only %s, one legend, no other view (got: %s)" % (stage, shown, state))
print("all checks passed")
