"""Batch hex meshing of a folder of surfaces over MPI, one model per rank at a time.

    mpiexec -n N pvbatch --symmetric scripts/batch_mesh.py --plugin PolycubePlugin.so \
        --input-dir DIR --output-dir OUT [--remesh coarse_bracket] [--hexes 3000] [--threads K]

Every rank runs this script (`--symmetric`: Debian's ParaView 5.11 pvbatch is MPI-enabled, and
without --symmetric only rank 0 runs the script while the others wait for it), takes the models
of DIR round robin by sorted file name, and meshes each alone, without data distribution: the
filters are the plugin's proxies (their properties set as in paraview.simple), executed on the
rank's own VTK objects. A model that fails is recorded with its stage and error message and the
rank goes on. Rank 0 waits for every rank and writes OUT/batch_report.json and
OUT/batch_report.md; each model's hex mesh is OUT/<name>_hexes.vtu.

Without MPI in the interpreter (`mpiexec -n N pvpython --no-mpi batch_mesh.py ...`; plain
pvpython aborts under mpiexec with "Client process should be run with one process!") the rank
and size come from OMPI_COMM_WORLD_RANK/SIZE (or PMI_RANK/PMI_SIZE) and rank 0 waits for the
others' result files. As root, OpenMPI needs --allow-run-as-root; --oversubscribe runs more
ranks than cores.
"""
import argparse
import json
import os
import re
import socket
import sys
import time

EXTENSIONS = (".obj", ".stl", ".ply", ".vtp", ".vtk")
STAGES = ("remesh", "label", "optimize", "classify", "deform", "extract")


def parse_arguments():
    parser = argparse.ArgumentParser(description="Batch hex meshing over MPI (pvbatch --symmetric).")
    parser.add_argument("--plugin", required=True, help="path of PolycubePlugin.so")
    parser.add_argument("--input-dir", required=True, help="folder of closed triangle surfaces")
    parser.add_argument("--output-dir", required=True, help="folder for hex meshes and the report")
    parser.add_argument("--remesh", default="coarse_bracket",
                        help="comma-separated model names remeshed first (CAD exports); 'all' for every model")
    parser.add_argument("--hexes", type=int, default=3000, help="approximate hex count per model")
    parser.add_argument("--threads", type=int, default=0,
                        help="threads per rank for the optimiser and deformation (default: cores / ranks)")
    parser.add_argument("--generations", type=int, default=300, help="optimiser generations at most")
    parser.add_argument("--wait", type=float, default=3600,
                        help="seconds rank 0 waits for the other ranks' results without MPI")
    return parser.parse_args()


def rank_and_size():
    """(rank, size, how): from ParaView's MPI process module, else from the launcher's variables."""
    from paraview import servermanager
    pm = servermanager.vtkProcessModule.GetProcessModule()
    if pm.GetNumberOfLocalPartitions() > 1:
        if not pm.GetSymmetricMPIMode():
            print("batch_mesh: error: pvbatch runs the script on rank 0 only; start it as "
                  "'mpiexec -n N pvbatch --symmetric batch_mesh.py ...'", flush=True)
            # The other ranks wait for rank 0's commands; a non-zero exit makes mpiexec end them.
            os._exit(2)
        return pm.GetPartitionId(), pm.GetNumberOfLocalPartitions(), "pvbatch --symmetric (MPI)"
    for rank_var, size_var in (("OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"), ("PMI_RANK", "PMI_SIZE")):
        if rank_var in os.environ and size_var in os.environ:
            return int(os.environ[rank_var]), int(os.environ[size_var]), "launcher variables %s/%s" % (rank_var, size_var)
    return 0, 1, "single process"


def barrier():
    from paraview import servermanager
    controller = servermanager.vtkProcessModule.GetProcessModule().GetGlobalController()
    controller.Barrier()


class Messages:
    """Collects the error and warning messages VTK objects emit (instead of printing them)."""

    def __init__(self):
        self.errors, self.warnings = [], []
        self.observed = []

    def watch(self, algorithm):
        from vtkmodules.vtkCommonCore import VTK_STRING

        def on_error(obj, event, text):
            self.errors.append(self.clean(text))

        def on_warning(obj, event, text):
            self.warnings.append(self.clean(text))
        on_error.CallDataType = VTK_STRING
        on_warning.CallDataType = VTK_STRING
        for target in (algorithm, algorithm.GetExecutive()):
            self.observed.append((target, target.AddObserver("ErrorEvent", on_error)))
            self.observed.append((target, target.AddObserver("WarningEvent", on_warning)))

    def unwatch(self):
        for target, tag in self.observed:
            target.RemoveObserver(tag)
        self.observed = []

    @staticmethod
    def clean(text):
        """'ERROR: In file, line N\\nvtkClass (0x..): message' -> 'message'."""
        text = re.sub(r"^(ERROR|Warning): In [^\n]*\n", "", text.strip())
        return re.sub(r"^\w+ \(0x[0-9a-f]+\): ", "", text).strip()

    def first_error(self):
        # The filter's own message comes first; the executive's "returned failure" follows it.
        useful = [e for e in self.errors if "returned failure for request" not in e]
        return (useful or self.errors or ["failed without a message"])[0]


def import_polycube(plugin):
    """The polycube Python package (the suite's XML reader and writer). Looked up on the Python
    path first, else beside the plugin: <libdir>/paraview-plugins/PolycubePlugin/PolycubePlugin.so
    and <libdir>/python3.X/site-packages/polycube, in the build tree and an installed prefix."""
    try:
        import polycube
    except ImportError:
        import glob
        libdir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(plugin))))
        sys.path[:0] = sorted(glob.glob(os.path.join(libdir, "python3*", "site-packages")))
        import polycube
    return polycube


def read_surface(path):
    from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
    from vtkmodules.vtkIOLegacy import vtkPolyDataReader
    from vtkmodules.vtkIOPLY import vtkPLYReader
    from polycube import vtkPolycubeXMLPolyDataReader  # also reads appended data (see its header)
    readers = {".obj": vtkOBJReader, ".stl": vtkSTLReader, ".ply": vtkPLYReader,
               ".vtp": vtkPolycubeXMLPolyDataReader, ".vtk": vtkPolyDataReader}
    reader = readers[os.path.splitext(path)[1].lower()]()
    reader.SetFileName(path)
    messages = Messages()
    messages.watch(reader)
    reader.Update()
    surface = reader.GetOutputDataObject(0)
    if messages.errors or surface is None or surface.GetNumberOfCells() == 0:
        raise RuntimeError("cannot read %s: %s" % (os.path.basename(path), messages.first_error()
                                                     if messages.errors else "no cells"))
    if path.lower().endswith(".obj") and surface.GetNumberOfPoints() > obj_vertex_count(path):
        # As the polycube CLI does: vtkOBJReader duplicates a vertex wherever its texture
        # coordinates or normals differ between faces; weld exactly coincident points back so
        # the seams do not open the surface. Only then: welding a file's own coincident
        # vertices would hide its defects. Point attributes are dropped (geometry only).
        from vtkmodules.vtkFiltersCore import vtkStaticCleanPolyData
        weld = vtkStaticCleanPolyData()
        weld.SetInputData(surface)
        weld.SetTolerance(0.0)
        weld.ConvertLinesToPointsOff()
        weld.ConvertPolysToLinesOff()
        weld.ConvertStripsToPolysOff()
        weld.RemoveUnusedPointsOff()
        weld.Update()
        surface = weld.GetOutput()
        surface.GetPointData().Initialize()
    return surface


def obj_vertex_count(path):
    """Number of 'v' lines of an OBJ file."""
    with open(path, errors="replace") as f:
        return sum(1 for line in f if line.startswith("v "))


def field(data, name, default=None):
    array = data.GetFieldData().GetArray(name) if data is not None else None
    return array.GetTuple1(0) if array is not None and array.GetNumberOfTuples() > 0 else default


class Pipeline:
    """The plugin's filter proxies, created once per rank, run on in-memory data."""

    def __init__(self, args, threads):
        from paraview import servermanager
        f = servermanager.filters
        self.remeshing = f.PolycubeSurfaceRemeshing()
        self.labeling = f.PolycubeInitialLabeling()
        self.optimizer = f.PolycubeLabelOptimizer()
        self.optimizer.MaximumGenerations = args.generations
        self.optimizer.NumberOfThreads = threads
        self.classifier = f.PolycubeCornerClassifier()
        self.deformation = f.PolycubeDeformation()
        self.deformation.NumberOfThreads = threads
        self.extraction = f.PolycubeHexExtraction()
        self.extraction.TargetHexCount = args.hexes

    def run(self, proxy, data, messages):
        """Runs one filter's VTK object on data; returns its algorithm, or None when it failed."""
        proxy.UpdateVTKObjects()
        algorithm = proxy.GetClientSideObject()
        messages.watch(algorithm)
        algorithm.SetInputDataObject(0, data)
        ok = algorithm.GetExecutive().Update() == 1 and not messages.errors
        messages.unwatch()
        return algorithm if ok else None


def mesh_model(pipeline, path, output_dir, remesh, log):
    """Meshes one surface; returns its record (never raises for a failing model)."""
    from polycube import vtkPolycubeXMLWriter
    name = os.path.splitext(os.path.basename(path))[0]
    record = {"model": name, "file": os.path.basename(path), "ok": False, "stages": []}
    start = time.monotonic()
    stage = "read"
    try:
        data = read_surface(path)
        record["triangles"] = data.GetNumberOfCells()
        plan = (["remesh"] if remesh else []) + ["label", "optimize", "classify", "deform", "extract"]
        proxies = {"remesh": pipeline.remeshing, "label": pipeline.labeling, "optimize": pipeline.optimizer,
                   "classify": pipeline.classifier, "deform": pipeline.deformation, "extract": pipeline.extraction}
        optimized = None
        for stage in plan:
            messages = Messages()
            begin = time.monotonic()
            # The deformation maps the optimiser's labeling (the classifier only reports on it).
            source = optimized if stage in ("classify", "deform") else data
            algorithm = pipeline.run(proxies[stage], source, messages)
            seconds = time.monotonic() - begin
            record["stages"].append({"stage": stage, "seconds": round(seconds, 3), "ok": algorithm is not None})
            if messages.warnings:
                record.setdefault("warnings", []).extend("%s: %s" % (stage, w) for w in messages.warnings)
            if algorithm is None:
                raise RuntimeError(messages.first_error())
            output = algorithm.GetOutputDataObject(0)
            copy = output.NewInstance()
            copy.ShallowCopy(output)
            if stage == "remesh":
                record["remeshed_triangles"] = copy.GetNumberOfCells()
            elif stage == "optimize":
                optimized = copy
                record["optimizer_valid"] = bool(field(copy, "OptimizerValid", 0))
                record["changed_triangles"] = int(field(copy, "OptimizerChangedTriangles", -1))
            elif stage == "classify":
                record["charts"] = int(field(copy, "NumberOfCharts", -1))
                record["validity_energy"] = field(copy, "ValidityEnergy")
                record["enhanced_valid"] = bool(field(copy, "EnhancedValid", 0))
                record["traditional_valid"] = bool(field(copy, "TraditionalValid", 0))
                continue
            elif stage == "deform":
                record["tets"] = copy.GetNumberOfCells()
            elif stage == "extract":
                record["hexes"] = int(field(copy, "NumberOfHexes", copy.GetNumberOfCells()))
                record["min_scaled_jacobian"] = field(copy, "MinScaledJacobian")
                record["mean_scaled_jacobian"] = field(copy, "MeanScaledJacobian")
                record["inverted_hexes"] = int(field(copy, "InvertedHexes", -1))
                record["output"] = os.path.join(output_dir, name + "_hexes.vtu")
                if not vtkPolycubeXMLWriter.WriteData(copy, record["output"]):
                    raise RuntimeError("cannot write " + record["output"])
            data = copy
        record["ok"] = True
    except Exception as e:  # a failing model is recorded; the batch goes on
        record["failed_stage"] = stage
        record["message"] = str(e) or type(e).__name__
    record["seconds"] = round(time.monotonic() - start, 3)
    log("%s: %s (%.1f s)%s" % (name, "ok" if record["ok"] else "failed in " + record["failed_stage"],
                               record["seconds"], "" if record["ok"] else ": " + record["message"][:300]))
    return record


def markdown(report):
    lines = ["# Batch meshing report", "",
             "%d ranks (%s) on %s; %d models, %d meshed, %d failed; wall %.1f s." % (
                 report["size"], report["launcher"], ", ".join(sorted(set(r["host"] for r in report["ranks"]))),
                 len(report["models"]), sum(m["ok"] for m in report["models"]),
                 sum(not m["ok"] for m in report["models"]), report["seconds"]), "",
             "| rank | models | seconds |", "|---|---|---|"]
    for r in report["ranks"]:
        lines.append("| %d | %s | %.1f |" % (r["rank"], ", ".join(r["models"]) or "-", r["seconds"]))
    lines += ["", "| model | rank | result | triangles | hexes | min SJ | mean SJ | seconds | message |",
              "|---|---|---|---|---|---|---|---|---|"]
    fmt = lambda v, spec: "" if v is None else spec % v
    for m in report["models"]:
        lines.append("| %s | %d | %s | %s | %s | %s | %s | %.1f | %s |" % (
            m["model"], m["rank"], "ok" if m["ok"] else "failed in " + m["failed_stage"],
            fmt(m.get("triangles"), "%d"), fmt(m.get("hexes"), "%d"), fmt(m.get("min_scaled_jacobian"), "%.3f"),
            fmt(m.get("mean_scaled_jacobian"), "%.3f"), m["seconds"],
            m.get("message", "").replace("|", "/").replace("\n", " ")))
    return "\n".join(lines) + "\n"


def main():
    args = parse_arguments()
    rank, size, launcher = rank_and_size()
    host = socket.gethostname()
    log = lambda text: print("[rank %d/%d] %s" % (rank, size, text), flush=True)
    os.makedirs(args.output_dir, exist_ok=True)
    models = sorted(f for f in os.listdir(args.input_dir) if f.lower().endswith(EXTENSIONS))
    mine = models[rank::size]
    threads = args.threads or max(1, (os.cpu_count() or 1) // size)
    log("%s; %d models, this rank: %s; %d threads" % (launcher, len(models), ", ".join(mine) or "none", threads))

    from paraview.simple import LoadPlugin
    start = time.monotonic()
    records = []
    try:
        LoadPlugin(args.plugin, remote=False, ns=globals())
        import_polycube(args.plugin)
        pipeline = Pipeline(args, threads)
    except Exception as e:  # without the plugin no model can be meshed: record that for each one
        pipeline = None
        setup_error = "cannot load the plugin %s: %s" % (args.plugin, e)
        log(setup_error)
    remesh = set(args.remesh.split(","))
    for f in mine:
        name = os.path.splitext(f)[0]
        if pipeline is None:
            records.append({"model": name, "file": f, "ok": False, "failed_stage": "setup",
                            "message": setup_error, "seconds": 0.0, "stages": []})
            continue
        records.append(mesh_model(pipeline, os.path.join(args.input_dir, f), args.output_dir,
                                  "all" in remesh or name in remesh, log))
    for r in records:
        r["rank"] = rank
    mine_report = {"rank": rank, "host": host, "pid": os.getpid(), "models": [r["model"] for r in records],
                   "seconds": round(time.monotonic() - start, 3), "records": records}
    part = os.path.join(args.output_dir, ".batch_rank%d.json" % rank)
    with open(part + ".tmp", "w") as out:
        json.dump(mine_report, out)
    os.replace(part + ".tmp", part)

    if launcher.startswith("pvbatch"):
        barrier()
    if rank != 0:
        return 0
    parts, deadline = [], time.monotonic() + args.wait
    for r in range(size):
        path = os.path.join(args.output_dir, ".batch_rank%d.json" % r)
        while not os.path.exists(path) and time.monotonic() < deadline:
            time.sleep(0.5)
        if os.path.exists(path):
            with open(path) as f:
                parts.append(json.load(f))
            os.remove(path)
        else:
            parts.append({"rank": r, "host": "?", "pid": 0, "models": [], "seconds": 0.0, "records": [],
                          "missing": "rank %d reported nothing within %g s" % (r, args.wait)})
    all_records = sorted((rec for p in parts for rec in p["records"]), key=lambda rec: rec["file"])
    report = {"size": size, "launcher": launcher, "input_dir": os.path.abspath(args.input_dir),
              "cores": os.cpu_count(), "load_average": list(os.getloadavg()),
              "seconds": round(time.monotonic() - start, 3),
              "ranks": [{k: p[k] for k in ("rank", "host", "pid", "models", "seconds")} for p in parts],
              "models": all_records}
    missing = [p["missing"] for p in parts if "missing" in p]
    if missing:
        report["missing"] = missing
    with open(os.path.join(args.output_dir, "batch_report.json"), "w") as f:
        json.dump(report, f, indent=1)
    with open(os.path.join(args.output_dir, "batch_report.md"), "w") as f:
        f.write(markdown(report))
    log("report: %s (%d meshed, %d failed)" % (os.path.join(args.output_dir, "batch_report.md"),
                                                sum(m["ok"] for m in all_records), sum(not m["ok"] for m in all_records)))
    return 1 if missing else 0


if __name__ == "__main__":
    code = main()
    # sys.exit inside pvbatch ends the process without MPI_Finalize (mpiexec then reports an
    # abnormal termination), so exit explicitly only on failure.
    if code:
        sys.exit(code)
