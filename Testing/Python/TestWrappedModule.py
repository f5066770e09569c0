"""Uses the Python-wrapped PolycubeFilters module directly as VTK classes (no plugin, no proxies).

ctest puts the build tree's `polycube` package on PYTHONPATH (see Testing/Integration).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from polycube_test_support import check, parse_arguments

args = parse_arguments()

import polycube  # noqa: E402 -- after the argument check, so a usage error reads first
from polycube import vtkPolycubeCornerClassifier, vtkPolycubeInitialLabeling  # noqa: E402
from vtkmodules.vtkCommonExecutionModel import vtkPolyDataAlgorithm  # noqa: E402
from vtkmodules.vtkIOGeometry import vtkOBJReader  # noqa: E402

check(os.path.dirname(polycube.__file__).startswith(tuple(os.environ.get("PYTHONPATH", "").split(os.pathsep))),
      "polycube imported from PYTHONPATH (%s)" % os.path.dirname(polycube.__file__))
labeling = vtkPolycubeInitialLabeling()
check(isinstance(labeling, vtkPolyDataAlgorithm), "vtkPolycubeInitialLabeling is a vtkPolyDataAlgorithm")
check(labeling.GetMethod() == vtkPolycubeInitialLabeling.GRAPH_CUT and labeling.GetFidelity() == 3.0,
      "wrapped getters and enum constants: Graph Cut, fidelity 3")

reader = vtkOBJReader()
reader.SetFileName(os.path.join(args.data, "fandisk.obj"))
labeling.SetInputConnection(reader.GetOutputPort())
labeling.Update()
surface = labeling.GetOutput()
labels = surface.GetCellData().GetArray("PolycubeLabel")
check(labels is not None and labels.GetNumberOfTuples() == 12946, "12946 fandisk triangles labeled")
low, high = labels.GetRange()
check(0 <= low and high <= 5, "labels in 0..5 (got %g..%g)" % (low, high))

# Independent truth: a closest-axis labeling gives every triangle the axis direction nearest its
# normal, which we recompute here from the points.
baseline = vtkPolycubeInitialLabeling()
baseline.SetInputConnection(reader.GetOutputPort())
baseline.SetMethodToClosestAxis()
baseline.Update()
output = baseline.GetOutput()
closest = output.GetCellData().GetArray("PolycubeLabel")
points = output.GetPoints()
mismatches = 0
for cell in range(output.GetNumberOfCells()):
    ids = output.GetCell(cell).GetPointIds()
    a, b, c = (points.GetPoint(ids.GetId(k)) for k in range(3))
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    axis = max(range(3), key=lambda i: abs(n[i]))
    expected = 2 * axis + (0 if n[axis] > 0 else 1)
    mismatches += int(closest.GetValue(cell)) != expected
check(mismatches == 0, "closest-axis labels match the normals of all %d triangles (%d mismatches)"
      % (output.GetNumberOfCells(), mismatches))

classifier = vtkPolycubeCornerClassifier()
classifier.SetInputConnection(labeling.GetOutputPort())
classifier.Update()
fields = classifier.GetOutput().GetFieldData()
corners = classifier.GetCornersOutput().GetNumberOfPoints()
check(corners == fields.GetArray("NumberOfCorners").GetValue(0) and corners > 0,
      "corner classifier's third output holds its %d corners" % corners)
check(classifier.GetLoopsOutput().GetNumberOfCells() == fields.GetArray("NumberOfLoops").GetValue(0),
      "loops output holds one polyline per loop")
print("all checks passed")
