"""Runs scripts/batch_mesh.py with 2 MPI ranks of pvbatch on 4 models and checks its report.

Models: mambo_B0 (real, meshes end to end), coarse_bracket.stl (remeshed first), an exact L-shaped
polycube of three voxels written here (with per-corner texture coordinates, which the OBJ reader
turns into split vertices that must be welded), and Data/bad/woody_open.obj (an open surface). Checks: the
open surface failed in the labeling stage with a message naming its boundary-edge count, which
this script counts itself; the others meshed without inverted hexes; the generated polycube's hex
mesh fills its known volume; mambo_B0's fills the volume its surface encloses; each rank meshed
the models round robin gives it, in a process of its own.

    pvpython --no-mpi TestBatchMesh.py --mpiexec MPIEXEC --pvbatch PVBATCH --script batch_mesh.py
        --plugin PolycubePlugin.so --data DATA --output DIR
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

parser = argparse.ArgumentParser()
for option in ("--mpiexec", "--pvbatch", "--script", "--plugin", "--data", "--output"):
    parser.add_argument(option, required=True)
args = parser.parse_args()


def check(condition, message):
    if not condition:
        print("FAILED: " + message, flush=True)
        sys.exit(1)
    print("ok: " + message, flush=True)


VOXEL = 6.0  # model units per voxel
SUBDIVISIONS = 3  # quads per voxel face edge
L_VOXELS = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]


def write_voxel_obj(path, voxels, n, size):
    """Closed surface of a face-connected voxel union: every voxel face not shared by two voxels,
    split into n x n quads of two triangles, outward-oriented, vertices shared (texture
    coordinates are not)."""
    cells = set(voxels)
    index, points, triangles = {}, [], []

    def vertex(p):
        if p not in index:
            index[p] = len(points) + 1
            points.append(p)
        return index[p]
    for (x, y, z) in voxels:
        for axis in range(3):
            for sign in (1, -1):
                neighbour = [x, y, z]
                neighbour[axis] += sign
                if tuple(neighbour) in cells:
                    continue
                u, v = (axis + 1) % 3, (axis + 2) % 3
                if sign < 0:  # keep (u, v, normal) right-handed so triangles face outwards
                    u, v = v, u
                base = [x * n, y * n, z * n]
                base[axis] += n if sign > 0 else 0
                for i in range(n):
                    for j in range(n):
                        corners = []
                        for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                            p = list(base)
                            p[u] += i + di
                            p[v] += j + dj
                            corners.append(vertex(tuple(p)))
                        triangles.append((corners[0], corners[1], corners[2]))
                        triangles.append((corners[0], corners[2], corners[3]))
    with open(path, "w") as f:
        for p in points:
            f.write("v %g %g %g\n" % tuple(c * size / n for c in p))
        # Texture coordinates per triangle corner: vtkOBJReader then splits every vertex per face,
        # as in many real OBJ exports, and batch_mesh.py must weld them back (as the CLI does).
        for i, t in enumerate(triangles):
            f.write("vt 0 0\nvt 1 0\nvt 0 1\n")
            f.write("f %d/%d %d/%d %d/%d\n" % (t[0], 3 * i + 1, t[1], 3 * i + 2, t[2], 3 * i + 3))
    return len(triangles)


def obj_boundary_edges(path):
    """Edges used by exactly one face of an OBJ file (independent of the project's checks)."""
    count = {}
    with open(path) as f:
        for line in f:
            if line.startswith("f "):
                ids = [int(tok.split("/")[0]) for tok in line.split()[1:]]
                for a, b in zip(ids, ids[1:] + ids[:1]):
                    key = (min(a, b), max(a, b))
                    count[key] = count.get(key, 0) + 1
    return sum(1 for c in count.values() if c == 1)


def hex_volume(path):
    from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    sizes = vtkCellSizeFilter()
    sizes.SetInputConnection(reader.GetOutputPort())
    sizes.ComputeSumOn()
    sizes.Update()
    grid = sizes.GetOutput()
    return grid.GetFieldData().GetArray("Volume").GetValue(0), grid.GetNumberOfCells()


def enclosed_volume(path):
    from vtkmodules.vtkFiltersCore import vtkMassProperties
    from vtkmodules.vtkIOGeometry import vtkOBJReader
    reader = vtkOBJReader()
    reader.SetFileName(path)
    mass = vtkMassProperties()
    mass.SetInputConnection(reader.GetOutputPort())
    mass.Update()
    return mass.GetVolume()


inputs = os.path.join(args.output, "batch_inputs")
outputs = os.path.join(args.output, "batch_outputs")
for d in (inputs, outputs):
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
shutil.copy(os.path.join(args.data, "mambo_B0.obj"), inputs)
shutil.copy(os.path.join(args.data, "coarse_bracket.stl"), inputs)
shutil.copy(os.path.join(args.data, "bad", "woody_open.obj"), inputs)
# Sorted names put mambo_B0 (the slow one) and woody_open (fails at once) on rank 1.
write_voxel_obj(os.path.join(inputs, "voxel_L.obj"), L_VOXELS, SUBDIVISIONS, VOXEL)

command = [args.mpiexec, "-n", "2", "--oversubscribe"]
if os.geteuid() == 0:
    command.append("--allow-run-as-root")
command += [args.pvbatch, "--symmetric", args.script, "--plugin", args.plugin,
            "--input-dir", inputs, "--output-dir", outputs, "--remesh", "coarse_bracket", "--hexes", "1500"]
# A parent MPI singleton's variables would make mpiexec's children join the wrong job.
env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "PMI_"))}
print(" ".join(command), flush=True)
proc = subprocess.run(command, env=env, capture_output=True, text=True, timeout=240)
print(proc.stdout)
print(proc.stderr[-3000:])
check(proc.returncode == 0, "mpiexec -n 2 pvbatch --symmetric batch_mesh.py exited 0 (got %d)" % proc.returncode)

with open(os.path.join(outputs, "batch_report.json")) as f:
    report = json.load(f)
check(os.path.exists(os.path.join(outputs, "batch_report.md")), "Markdown report written")
check(report["size"] == 2 and report["launcher"].startswith("pvbatch"), "2 MPI ranks of pvbatch (%s)" % report["launcher"])
models = {m["model"]: m for m in report["models"]}
check(sorted(models) == ["coarse_bracket", "mambo_B0", "voxel_L", "woody_open"], "all 4 models reported: %s" % sorted(models))

bad = models["woody_open"]
boundary = obj_boundary_edges(os.path.join(args.data, "bad", "woody_open.obj"))
check(not bad["ok"] and bad["failed_stage"] == "label", "woody_open failed in the labeling stage")
check("open surface: %d boundary edges" % boundary in bad.get("message", ""),
      "its message names its %d boundary edges: %r" % (boundary, bad.get("message")))

for name in ("coarse_bracket", "mambo_B0", "voxel_L"):
    m = models[name]
    check(m["ok"], "%s meshed (%s)" % (name, m.get("message", "")))
    check(m["hexes"] > 100 and m["inverted_hexes"] == 0 and m["min_scaled_jacobian"] > 0,
          "%s: %d hexes, none inverted, min scaled Jacobian %.3f" % (name, m["hexes"], m["min_scaled_jacobian"]))
    volume, cells = hex_volume(m["output"])
    check(cells == m["hexes"], "%s: the written mesh holds the reported %d hexes" % (name, cells))
    m["hex_volume"] = volume
check(models["coarse_bracket"]["remeshed_triangles"] > models["coarse_bracket"]["triangles"],
      "coarse_bracket remeshed first (%d -> %d triangles)" % (models["coarse_bracket"]["triangles"],
                                                            models["coarse_bracket"]["remeshed_triangles"]))

# An exact polycube is its own polycube: the hexes fill it exactly and are cubes.
truth = len(L_VOXELS) * VOXEL ** 3
got = models["voxel_L"]["hex_volume"]
check(abs(got - truth) <= 1e-3 * truth, "voxel_L hexes fill its volume %.1f (got %.3f)" % (truth, got))
check(models["voxel_L"]["min_scaled_jacobian"] > 0.999, "voxel_L hexes are cubes (min SJ %.4f)"
      % models["voxel_L"]["min_scaled_jacobian"])
enclosed = enclosed_volume(os.path.join(args.data, "mambo_B0.obj"))
got = models["mambo_B0"]["hex_volume"]
check(abs(got - enclosed) <= 0.02 * enclosed, "mambo_B0 hexes fill its enclosed volume %.1f within 2%% (got %.1f)"
      % (enclosed, got))

ranks = {r["rank"]: r for r in report["ranks"]}
check(sorted(ranks) == [0, 1], "both ranks reported")
check(ranks[0]["models"] == ["coarse_bracket", "voxel_L"] and ranks[1]["models"] == ["mambo_B0", "woody_open"],
      "round robin by sorted name: rank 0 %s, rank 1 %s" % (ranks[0]["models"], ranks[1]["models"]))
check(ranks[0]["pid"] != ranks[1]["pid"], "the ranks are two processes (pids %d, %d)" % (ranks[0]["pid"], ranks[1]["pid"]))
check(all(models[n]["rank"] == r for r in (0, 1) for n in ranks[r]["models"]), "each record names the rank that made it")
print("all checks passed")
