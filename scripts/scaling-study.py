"""Scaling study: one model remeshed to growing sizes, time per stage against triangle count.

The model (default mambo_B0, a CAD part whose sharp features the remesher keeps, so the labeling
stays the same polycube at every size) is remeshed by `polycube remesh --edge-length L` with L
chosen for each target count (triangles ~ area / L^2); each size is meshed by `polycube run`
(in-process seconds per stage from its report, peak RSS of the process). Exponents are
least-squares slopes of log(seconds) against log(triangles) over the sizes in the fit range.

    /usr/bin/python3 scripts/scaling-study.py [--build DIR] [--model NAME] [--sizes 5000,20000,80000,320000]
        [--fit 20000,320000] [--runs 1] [--output DIR] [--plots DIR]
    /usr/bin/python3 scripts/scaling-study.py --model rocker-arm --subdivide 0,1,2 ...

With --subdivide the sizes are the model split by vtkLinearSubdivisionFilter that many times
(1x, 4x, 16x the triangles): the same surface, exactly, only finer, so every size should give
the same polycube (the charts and corners of each size are in the table), and the fit spans
every size.

Writes OUTPUT/scaling.json, OUTPUT/scaling.md and PLOTS/scaling.png. The hex extraction keeps its
default target of 3000 hexes at every size (it then scales with the tet mesh it samples).
"""
import argparse
import importlib.util
import json
import math
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_spec = importlib.util.spec_from_file_location("bench_pipeline", os.path.join(HERE, "scripts", "bench-pipeline.py"))
bench = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench)
STAGES = ("label", "optimize", "classify", "deform", "extract")


def remesh(polycube, model, path, edge_length=None):
    """Remeshes model into path; returns (triangles, edge length used)."""
    command = [polycube, "remesh", model, "-o", path]
    if edge_length:
        command += ["--edge-length", "%.6g" % edge_length]
    proc = subprocess.run(command, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(bench.error_message(proc.stdout, proc.stderr))
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    out = reader.GetOutput()
    length = out.GetFieldData().GetArray("RemeshTargetEdgeLength")
    return out.GetNumberOfCells(), (length.GetValue(0) if length else edge_length)


def subdivide(model, path, levels):
    """Writes model split `levels` times by vtkLinearSubdivisionFilter to path; returns its triangles."""
    from vtkmodules.vtkFiltersCore import vtkCleanPolyData
    from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter
    from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    reader = vtkSTLReader() if model.lower().endswith(".stl") else vtkOBJReader()
    reader.SetFileName(model)
    clean = vtkCleanPolyData()
    clean.SetInputConnection(reader.GetOutputPort())
    clean.Update()
    surface = clean.GetOutput()
    if levels > 0:
        split = vtkLinearSubdivisionFilter()
        split.SetInputData(surface)
        split.SetNumberOfSubdivisions(levels)
        split.Update()
        surface = split.GetOutput()
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(surface)
    writer.SetDataModeToBinary()  # inline: Debian 12's current expat cannot read appended data
    if not writer.Write():
        raise RuntimeError("cannot write " + path)
    return surface.GetNumberOfCells()


def misses_gate(run):
    """Whether `polycube run` wrote a mesh that misses a quality gate (exit 3 with hexes)."""
    return run["exit_code"] == 3 and bool(run["report"].get("hexes"))


def slope(points):
    """Least-squares slope of log y against log x; None with fewer than two points."""
    pts = [(math.log(x), math.log(y)) for x, y in points if x > 0 and y > 0]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else None


def plot(rows, exponents, fit, path, title):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for j, stage in enumerate(STAGES + ("total",)):
        pts = [(r["triangles"], r["seconds"][stage]) for r in rows if r["seconds"].get(stage)]
        if not pts:
            continue
        e = exponents.get(stage)
        label = "%s (exponent %.2f)" % (stage, e) if e is not None else stage
        style = dict(color="black", linewidth=2.5) if stage == "total" else dict(color="C%d" % j)
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=label, **style)
        failed = [r for r in rows if r.get("failed_stage") == stage]
        for r in failed:
            ax.plot([r["triangles"]], [r["seconds"].get(stage, 1e-3)], "x", color="red", markersize=14, mew=3)
    xs = [r["triangles"] for r in rows]
    ref = [r for r in rows if r["seconds"].get("total")]
    if ref:
        x0, y0 = ref[0]["triangles"], ref[0]["seconds"]["total"]
        ax.loglog([min(xs), max(xs)], [y0 * (min(xs) / x0), y0 * (max(xs) / x0)], ":", color="gray", label="slope 1")
    ax.axvspan(fit[0], fit[1], color="gray", alpha=0.08, label="fit range")
    ax.set_xlabel("triangles")
    ax.set_ylabel("seconds inside `polycube run`")
    ax.set_title(title, fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=bench.default_build())
    parser.add_argument("--data", default=os.path.join(HERE, "Data"))
    parser.add_argument("--model", default="mambo_B0")
    parser.add_argument("--sizes", default="5000,20000,80000,320000")
    parser.add_argument("--subdivide", default="", help="linear subdivision levels instead of remeshed sizes, e.g. 0,1,2")
    parser.add_argument("--fit", default="20000,320000", help="triangle range of the fitted exponents")
    parser.add_argument("--runs", type=int, default=1, help="runs per size (median)")
    parser.add_argument("--output", default=os.path.join(HERE, "bench-out"))
    parser.add_argument("--plots", default="")
    parser.add_argument("--timeout", type=float, default=7200, help="seconds per run")
    parser.add_argument("--from-json", default="", help="re-render an earlier scaling.json (no runs)")
    args = parser.parse_args()
    if args.from_json:
        with open(args.from_json) as f:
            earlier = json.load(f)
        finish(earlier["rows"], earlier["machine"], earlier["model"], earlier.get("runs", 1), earlier["fit_range"],
               args.output, args.plots or args.output)
        return
    polycube = os.path.join(args.build, "bin", "polycube")
    if not os.access(polycube, os.X_OK):
        sys.exit("scaling-study: no %s (build first)" % polycube)
    model = bench.models_in(args.data, [args.model])[0]
    sizes = [int(s) for s in args.sizes.split(",")]
    fit = [float(s) for s in args.fit.split(",")]
    info = bench.machine()
    print("machine: " + bench.machine_line(info), flush=True)
    work = os.path.join(args.output, "scaling")
    os.makedirs(work, exist_ok=True)

    levels = [int(s) for s in args.subdivide.split(",")] if args.subdivide else []
    if levels:
        sizes = levels
    else:
        # Calibrate: the automatic edge length gives n0 triangles; triangles ~ 1 / L^2.
        n0, l0 = remesh(polycube, model, os.path.join(work, "calibration.vtp"))
        print("calibration: automatic edge length %.4g -> %d triangles" % (l0, n0), flush=True)
    rows = []
    for target in sizes:
        if levels:
            surface = os.path.join(work, "%s_x%d.vtp" % (args.model, 4 ** target))
            n, length = subdivide(model, surface, target), 0.0
            target = n
        else:
            surface = os.path.join(work, "%s_%d.vtp" % (args.model, target))
            length = l0 * math.sqrt(n0 / target)
            n, _ = remesh(polycube, model, surface, length)
            if abs(n - target) > 0.15 * target:  # one correction with the measured density
                length *= math.sqrt(n / target)
                n, _ = remesh(polycube, model, surface, length)
        runs = []
        for run in range(args.runs):
            out = os.path.join(work, "%s_%d_run%d" % (args.model, target, run))
            print("%d triangles (edge length %.4g): run %d/%d" % (n, length, run + 1, args.runs), flush=True)
            runs.append(bench.run_pipeline(polycube, surface, out, None, args.timeout))
            r = runs[-1]
            print("  %s, %.1f s, %.0f MiB: %s" % ("ok" if r["ok"] else "mesh misses a gate" if misses_gate(r)
                                                else "FAILED in " + r["report"].get("failed_stage", "?"),
                                                r["seconds"], r["peak_rss_mib"],
                                                ", ".join("%s %.2f s" % (s["stage"], s["seconds"])
                                                          for s in r["report"].get("stages", []))), flush=True)
        seconds = {}
        for stage in STAGES:
            values = [s["seconds"] for r in runs for s in r["report"].get("stages", []) if s["stage"] == stage and s["ok"]]
            if values:
                seconds[stage] = statistics.median(values)
        ok = [r for r in runs if r["ok"]]
        meshed = [r for r in runs if r["ok"] or misses_gate(r)]
        if meshed:
            seconds["total"] = statistics.median(r["report"]["total_seconds"] for r in meshed)
        first = runs[0]
        row = {"target": target, "triangles": n, "edge_length": length, "seconds": seconds, "ok_runs": len(ok),
               "runs": len(runs), "wall_seconds": statistics.median(r["seconds"] for r in runs),
               "peak_rss_mib": statistics.median(r["peak_rss_mib"] for r in runs),
               "tets": first["report"].get("map", {}).get("tets"), "hexes": first["report"].get("hexes", {}).get("count"),
               "min_sj": first["report"].get("hexes", {}).get("min_scaled_jacobian"),
               "charts": first["report"].get("labeling", {}).get("charts"),
               "corners": first["report"].get("labeling", {}).get("corners"),
               "proxy_triangles": first["report"].get("labeling", {}).get("proxy_triangles"),
               "max_inverted_hex": first["report"].get("hexes", {}).get("inverted"),
               "hausdorff": first["report"].get("hexes", {}).get("relative_hausdorff")}
        if misses_gate(first):
            row["gate_failure"] = "; ".join(first["report"].get("quality_gates", {}).get("failures", [])) or "a gate"
            row["exit_code"] = first["exit_code"]
        elif not first["ok"]:
            row["failed_stage"] = first["report"].get("failed_stage", "?")
            row["message"] = first.get("message", "")
            row["exit_code"] = first["exit_code"]
            if not first["report"]:  # the process died before writing its report
                row["message"] = "process ended with exit code %d and no report; %s" % (first["exit_code"], row["message"])
        rows.append(row)
    info["load_average_end"] = list(os.getloadavg())

    if levels:
        fit = [min(r["triangles"] for r in rows), max(r["triangles"] for r in rows)]
    finish(rows, info, args.model, args.runs, fit, args.output, args.plots or args.output,
           "subdivided" if levels else "remeshed")


def finish(rows, info, model, runs, fit, output, plots, how="remeshed"):
    """Exponents, JSON, Markdown table and plot of measured rows."""
    in_fit = [r for r in rows if fit[0] * 0.85 <= r["triangles"] <= fit[1] * 1.15]
    exponents, exponent_sizes = {}, {}
    for stage in STAGES + ("total",):
        # Over the sizes of the range where the stage succeeded (two at least); the sizes used
        # are reported beside it.
        pts = [(r["triangles"], r["seconds"][stage]) for r in in_fit if stage in r["seconds"]]
        if len(pts) >= 2:
            exponents[stage] = slope(pts)
            exponent_sizes[stage] = [p[0] for p in pts]
    reached = [r for r in rows if "deform" in r["seconds"]] or rows
    dominant = max((s for s in STAGES if s in reached[-1]["seconds"]), key=lambda s: reached[-1]["seconds"][s], default=None)
    with open(os.path.join(output, "scaling.json"), "w") as f:
        json.dump({"machine": info, "model": model, "runs": runs, "fit_range": fit, "rows": rows, "exponents": exponents,
                   "exponent_sizes": exponent_sizes,
                   "dominant_stage_at_largest": dominant}, f, indent=1)

    lines = ["| triangles | proxy | charts | corners | tets | hexes | min SJ | inverted | Hausdorff | " + " | ".join(STAGES)
             + " | total (s) | peak RSS (MiB) | result |",
             "|---" * (len(STAGES) + 12) + "|"]
    for r in rows:
        cell = lambda s: "%.2f" % r["seconds"][s] if s in r["seconds"] else "-"
        text = lambda v, f="%s": f % v if v is not None else ""
        lines.append("| %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.0f | %s |" % (
            r["triangles"], text(r.get("proxy_triangles")) or "-", text(r["charts"]), text(r.get("corners")),
            text(r["tets"]), text(r["hexes"]), text(r["min_sj"], "%.3f"), text(r.get("max_inverted_hex")),
            text(r.get("hausdorff") and 100 * r["hausdorff"], "%.2f %%"), " | ".join(cell(s) for s in STAGES),
            cell("total"), r["peak_rss_mib"],
            "exit 3: %s" % r["gate_failure"][:200] if "gate_failure" in r
            else "ok" if "failed_stage" not in r else "failed in %s: %s" % (r["failed_stage"], r["message"][:200])))
    lines.append("")
    lines.append("Exponents (log-log slope over the sizes from %d to %d triangles where the stage ran): %s."
                 " Dominant stage at the largest size that reached it: %s." % (
                     fit[0], fit[1], ", ".join("%s %.2f (%s)" % (s, e, "-".join("%dk" % round(n / 1000) for n in exponent_sizes[s]))
                                               for s, e in exponents.items() if e is not None) or "none", dominant))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(output, "scaling.md"), "w") as f:
        f.write(text)
    print(text)
    title = ("%s %s; %d run(s) per size; %d cores (%s) shared, load average %.1f-%.1f"
             % (model, how, runs, info["cores"], info["cpu"], info["load_average"][0], info["load_average_end"][0]))
    if plot(rows, exponents, fit, os.path.join(plots, "scaling.png"), title):
        print("plot: " + os.path.join(plots, "scaling.png"))


if __name__ == "__main__":
    main()
