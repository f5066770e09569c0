"""What a user gets from `polycube run` opens in plain ParaView: runs the CLI on a bundled model,
then reads every file it wrote back with ParaView's own readers (no plugin loaded: a user's stock
pvpython) and counts what is in it, and renders the README's two pictures with
scripts/render.py, which must show the mesh (a reasonable share of pixels off the background).

Fails on files that read as empty, which is what ParaView 5.11 makes of VTK's default appended
XML data on Debian 12 with its current libexpat1."""
import argparse
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from polycube_test_support import check  # noqa: E402

# Smallest share of the picture the rendered model must cover; the README pictures cover about
# 20-30 %, an empty render (legend and axes only) about 1 %.
MIN_FOREGROUND = 0.05

parser = argparse.ArgumentParser()
parser.add_argument("--cli", required=True, help="the polycube executable")
parser.add_argument("--render", required=True, help="scripts/render.py")
parser.add_argument("--pvpython", required=True)
parser.add_argument("--data", required=True)
parser.add_argument("--output", required=True)
parser.add_argument("--model", default="mambo_B0.obj")
args = parser.parse_args()

name = os.path.splitext(args.model)[0]
out = os.path.join(args.output, "run_outputs")
shutil.rmtree(out, ignore_errors=True)
run = subprocess.run([args.cli, "run", os.path.join(args.data, args.model), "-o", out],
                     capture_output=True, text=True, timeout=300)
print(run.stdout)
print(run.stderr)
check(run.returncode == 0, "polycube run exited 0 (got %d)" % run.returncode)
with open(os.path.join(out, name + "_report.json")) as f:
    report = json.load(f)

from paraview import servermanager  # noqa: E402
from paraview.simple import Delete, OpenDataFile  # noqa: E402

# What each file must hold, from the report where it says.
expected_cells = {"hexes.vtu": report["hexes"]["count"], "tets.vtu": report["map"]["tets"]}
files = sorted(os.listdir(out))
check(len(files) >= 9, "polycube run wrote its outputs: %s" % files)
for file in files:
    path = os.path.join(out, file)
    kind = file[len(name) + 1:]
    if file.endswith(".json"):
        continue
    reader = OpenDataFile(path)
    check(reader is not None, "ParaView has a reader for %s" % file)
    reader.UpdatePipeline()
    data = servermanager.Fetch(reader)
    if file.endswith(".csv"):
        rows = data.GetNumberOfRows()
        check(rows > 0 and data.GetNumberOfColumns() > 3, "%s reads as a table of %d rows" % (file, rows))
    else:
        cells = data.GetNumberOfCells()
        arrays = data.GetCellData().GetNumberOfArrays() + data.GetPointData().GetNumberOfArrays()
        want = expected_cells.get(kind)
        check(cells > 0 and (want is None or cells == want),
              "%s reads with ParaView's reader: %d cells%s, %d arrays" % (
                  file, cells, "" if want is None else " (report: %d)" % want, arrays))
        check(data.GetFieldData().GetNumberOfArrays() > 0 or kind in ("loops.vtp", "corners.vtp"),
              "%s keeps its field data" % file)
    Delete(reader)


def foreground_fraction(png):
    """Share of pixels that differ from the background colour (the corner pixel)."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    image_reader = vtkPNGReader()
    image_reader.SetFileName(png)
    image_reader.Update()
    pixels = image_reader.GetOutput().GetPointData().GetScalars()
    background = [pixels.GetComponent(0, k) for k in range(3)]
    count = pixels.GetNumberOfTuples()
    foreground = 0
    for i in range(0, count, 3):  # every third pixel is plenty for a share
        if max(abs(pixels.GetComponent(i, k) - background[k]) for k in range(3)) > 8:
            foreground += 1
    return foreground / float(len(range(0, count, 3)))


# The README's pictures, made as scripts/run-example.sh makes them.
for source, png, extra in ((name + "_hexes.vtu", name + "_hexes.png", ["--array", "ScaledJacobian", "--edges"]),
                           (name + "_optimized.vtp", name + "_labels.png", [])):
    picture = os.path.join(out, png)
    # Up to three tries, as run-example.sh: some virtual X servers make one pvpython launch in a
    # few crash while opening the display; a real failure fails three times.
    for attempt in range(3):
        render = subprocess.run([args.pvpython, "--force-offscreen-rendering", args.render,
                                 os.path.join(out, source), picture] + extra,
                                capture_output=True, text=True, timeout=120)
        print(render.stdout[-2000:])
        print(render.stderr[-2000:])
        if render.returncode == 0 and os.path.exists(picture):
            break
        print("render.py failed (attempt %d of 3)" % (attempt + 1))
    check(render.returncode == 0 and os.path.exists(picture), "render.py wrote %s" % png)
    share = foreground_fraction(picture)
    check(share >= MIN_FOREGROUND, "%s shows the model: %.1f %% of pixels off the background (at least %.0f %%)"
          % (png, 100 * share, 100 * MIN_FOREGROUND))
print("all checks passed")
