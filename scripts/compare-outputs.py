"""Compares two folders of `polycube run` outputs bit for bit (pvpython).

    pvpython scripts/compare-outputs.py REFERENCE_DIR NEW_DIR

Both folders hold one sub-folder per model as written by scripts/compare-outputs.sh; the models
in NEW_DIR are compared. For every
.vtp / .vtu: the same points (every coordinate equal), the same cells (types and connectivity)
and the same arrays (point, cell and field data: names, sizes, every value equal); for every run
table (.csv) and report.json: the same values. Timings (arrays, columns and keys whose name
contains "Seconds" or "seconds") are left out: they change from run to run. Arrays and report
keys the new outputs add are listed as notes; everything the reference holds must be there and
equal. Exit status 0 when it is, 1 otherwise (each difference is listed).
"""
import json
import os
import sys

import numpy
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader


# Outputs the new build adds (arrays, report keys): listed, not counted as differences; what the
# reference has must be there and equal.
notes = []


def is_timing(name):
    return "seconds" in (name or "").lower()


def read(path):
    reader = vtkXMLGenericDataObjectReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def values(array):
    """The array's values as a flat numpy array (strings as a list)."""
    if array.IsA("vtkDataArray"):
        return numpy_support.vtk_to_numpy(array).ravel()
    return [array.GetVariantValue(i).ToString() for i in range(array.GetNumberOfValues())]


def same(a, b):
    if isinstance(a, list) or isinstance(b, list):
        return list(a) == list(b)
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    return bool(numpy.array_equal(a, b, equal_nan=a.dtype.kind == "f"))


def first_difference(a, b):
    for i in range(min(len(a), len(b))):
        if not (a[i] == b[i] or (a[i] != a[i] and b[i] != b[i])):
            return i, a[i], b[i]
    return min(len(a), len(b)), None, None


def compare_arrays(kind, expected, got, differences, where):
    def names(data):
        return sorted(data.GetAbstractArray(i).GetName() for i in range(data.GetNumberOfArrays())
                      if not is_timing(data.GetAbstractArray(i).GetName()))
    missing = [n for n in names(expected) if n not in names(got)]
    if missing:
        differences.append("%s: %s arrays missing: %s" % (where, kind, missing))
    added = [n for n in names(got) if n not in names(expected)]
    if added:
        notes.append("%s: %s arrays added: %s" % (where, kind, added))
    for name in names(expected):
        if name in missing:
            continue
        a, b = values(expected.GetAbstractArray(name)), values(got.GetAbstractArray(name))
        if not same(a, b):
            i, x, y = first_difference(a, b)
            differences.append("%s: %s array %s differs (%d values, was %d), first at %d: %r vs %r"
                               % (where, kind, name, len(b), len(a), i, y, x))


def cell_lists(data):
    """Cell types, connectivity and offsets of a grid, or of a polydata's vertices, lines,
    polygons and strips."""
    if data.IsA("vtkUnstructuredGrid"):
        cells = data.GetCells()
        return (numpy_support.vtk_to_numpy(data.GetCellTypesArray()),
                numpy_support.vtk_to_numpy(cells.GetConnectivityArray()),
                numpy_support.vtk_to_numpy(cells.GetOffsetsArray()))
    parts = [data.GetVerts(), data.GetLines(), data.GetPolys(), data.GetStrips()]
    return (numpy.array([p.GetNumberOfCells() for p in parts]),
            numpy.concatenate([numpy_support.vtk_to_numpy(p.GetConnectivityArray()) for p in parts]),
            numpy.concatenate([numpy_support.vtk_to_numpy(p.GetOffsetsArray()) for p in parts]))


def compare_dataset(path_a, path_b, differences, where):
    a, b = read(path_a), read(path_b)
    if a.GetNumberOfPoints() != b.GetNumberOfPoints() or a.GetNumberOfCells() != b.GetNumberOfCells():
        differences.append("%s: %d points %d cells, was %d points %d cells" % (
            where, b.GetNumberOfPoints(), b.GetNumberOfCells(), a.GetNumberOfPoints(), a.GetNumberOfCells()))
        return
    if a.GetPoints() is not None and not same(values(a.GetPoints().GetData()), values(b.GetPoints().GetData())):
        differences.append("%s: points moved" % where)
    for name, x, y in zip(("cell types", "connectivity", "offsets"), cell_lists(a), cell_lists(b)):
        if not same(x, y):
            differences.append("%s: %s differ" % (where, name))
    compare_arrays("point", a.GetPointData(), b.GetPointData(), differences, where)
    compare_arrays("cell", a.GetCellData(), b.GetCellData(), differences, where)
    compare_arrays("field", a.GetFieldData(), b.GetFieldData(), differences, where)


def compare_csv(path_a, path_b, differences, where):
    def rows(path):
        with open(path) as f:
            lines = [line.rstrip("\n").split(",") for line in f if line.strip()]
        header = lines[0]
        keep = [i for i, name in enumerate(header) if not is_timing(name)]
        return [[line[i] for i in keep] for line in lines]
    ra, rb = rows(path_a), rows(path_b)
    if ra != rb:
        first = next((i for i, (x, y) in enumerate(zip(ra, rb)) if x != y), min(len(ra), len(rb)))
        differences.append("%s: differs first at line %d (%d lines, was %d)" % (where, first + 1, len(rb), len(ra)))


def strip_timings(value):
    if isinstance(value, dict):
        return {k: strip_timings(v) for k, v in value.items() if not is_timing(k)}
    if isinstance(value, list):
        return [strip_timings(v) for v in value]
    return value


def compare_json(path_a, path_b, differences, where):
    with open(path_a) as f:
        a = strip_timings(json.load(f))
    with open(path_b) as f:
        b = strip_timings(json.load(f))
    for key in ("input",):  # where the model was read from is not an output
        a.pop(key, None)
        b.pop(key, None)

    def walk(x, y, path):
        if isinstance(x, dict) and isinstance(y, dict):
            for key in x:
                if key not in y:
                    differences.append("%s: %s%s missing" % (where, path, key))
                else:
                    walk(x[key], y[key], path + key + ".")
            added = [key for key in y if key not in x]
            if added:
                notes.append("%s: %sadded %s" % (where, path, added))
        elif isinstance(x, list) and isinstance(y, list) and len(x) == len(y):
            for i, (u, v) in enumerate(zip(x, y)):
                walk(u, v, "%s%d." % (path, i))
        elif x != y:
            differences.append("%s: %s %s, was %s" % (where, path.rstrip("."), json.dumps(y), json.dumps(x)))
    walk(a, b, "")


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    reference, new = sys.argv[1], sys.argv[2]
    differences = []
    compared = 0
    models = sorted(m for m in os.listdir(new) if os.path.isdir(os.path.join(new, m)))
    for model in models:
        ref_dir = os.path.join(reference, model)
        if not os.path.isdir(ref_dir):
            differences.append("%s: not in the reference" % model)
            continue
        for file in sorted(os.listdir(ref_dir)):
            where = "%s/%s" % (model, file)
            path_a, path_b = os.path.join(ref_dir, file), os.path.join(new, model, file)
            if not os.path.exists(path_b):
                differences.append("%s: missing" % where)
                continue
            if file.endswith((".vtp", ".vtu")):
                compare_dataset(path_a, path_b, differences, where)
            elif file.endswith(".csv"):
                compare_csv(path_a, path_b, differences, where)
            elif file.endswith(".json"):
                compare_json(path_a, path_b, differences, where)
            else:
                continue
            compared += 1
    for n in notes:
        print("note: " + n)
    for d in differences:
        print("DIFFERENT " + d)
    print("%d files of %s compared, %d differences" % (compared, ", ".join(models), len(differences)))
    sys.exit(1 if differences else 0)


if __name__ == "__main__":
    main()
