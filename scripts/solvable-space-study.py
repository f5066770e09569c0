"""Solvable-space study: the traditional criterion against the validity theorem, per model.

For each model: is the graph-cut labeling valid under each criterion; what the optimiser reaches
in each ValidityMode (enhanced = the theorem, traditional = PolyCut/Evocube's criterion): Ev,
charts, corners by type, V6 corners and T2/T4 chart corners used, edges between opposite labels,
fidelity, changed triangles; and the hex quality where the result meshes. Each mode is one
`polycube run --mode M`; the labelings it writes are re-classified by `polycube validate --json`
and their T2/T4 corners (loops output) and opposite-label edges are counted here.

    /usr/bin/python3 scripts/solvable-space-study.py [--build DIR] [--models a,b] [--output DIR]
        [--update-doc Documentation/results.md] [--from-json OUTPUT/solvable_space.json]

Writes OUTPUT/solvable_space.json, .md and .png (Ev and hex quality per model and mode); with
--update-doc, also the plot as images/results/solvable_space.png next to that file, and replaces the section between
<!-- solvable-space-study:begin --> and <!-- solvable-space-study:end --> of that file.
"""
import argparse
import importlib.util
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_spec = importlib.util.spec_from_file_location("bench_pipeline", os.path.join(HERE, "scripts", "bench-pipeline.py"))
bench = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench)


def read_polydata(path):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def opposite_label_edges(surface, name="PolycubeLabel"):
    """Edges whose two triangles carry opposite labels (+X/-X, +Y/-Y, +Z/-Z)."""
    labels = surface.GetCellData().GetArray(name)
    owner = {}
    count = 0
    ids = surface.GetPolys().GetData()
    # vtkCellArray legacy layout: n, i0, i1, i2, n, ...
    values = [int(ids.GetValue(i)) for i in range(ids.GetNumberOfTuples())]
    cell, i = 0, 0
    while i < len(values):
        n = values[i]
        tri = values[i + 1:i + 1 + n]
        label = int(labels.GetValue(cell))
        for a, b in zip(tri, tri[1:] + tri[:1]):
            key = (min(a, b), max(a, b))
            if key in owner:
                other = owner.pop(key)
                count += other != label and other // 2 == label // 2
            else:
                owner[key] = label
        cell += 1
        i += n + 1
    return count


def loop_turns(loops):
    """Sums of the T2 and T4 chart corners over all boundary loops."""
    sums = {}
    for name in ("T2", "T4"):
        array = loops.GetCellData().GetArray(name)
        sums[name] = int(sum(array.GetValue(i) for i in range(array.GetNumberOfTuples()))) if array else None
    return sums


def validate(polycube, path):
    proc = subprocess.run([polycube, "validate", path, "--json"], capture_output=True, text=True)
    try:
        return json.loads(proc.stdout)
    except ValueError:
        return {"error": bench.error_message(proc.stdout, proc.stderr)}


def labeling_row(polycube, path, loops_path=None):
    v = validate(polycube, path)
    row = {k: v.get(k) for k in ("triangles", "EnhancedValid", "TraditionalValid", "ValidityEnergy",
                                 "InvalidityScore", "NumberOfCharts", "NumberOfCorners", "nV3", "nV5", "nV6",
                                 "nV6Connectivity3", "nV6Connectivity4", "nV6Connectivity6", "nErrorVertices")}
    row["opposite_label_edges"] = opposite_label_edges(read_polydata(path))
    if loops_path and os.path.exists(loops_path):
        row.update(loop_turns(read_polydata(loops_path)))
    return row


def study_model(polycube, model, work, modes, timeout, log):
    name = os.path.splitext(os.path.basename(model))[0]
    entry = {"model": name, "file": os.path.basename(model)}
    for mode in modes:
        out = os.path.join(work, name + "_" + mode)
        log("%s: polycube run --mode %s" % (name, mode))
        result = bench.run_pipeline(polycube, model, out, ["--mode", mode], timeout)
        report = result["report"]
        p = lambda suffix: os.path.join(out, name + "_" + suffix)
        if "graph_cut" not in entry and os.path.exists(p("labeled.vtp")):
            # The graph cut is deterministic and comes before the optimiser: one run suffices.
            entry["graph_cut"] = labeling_row(polycube, p("labeled.vtp"))
        row = {"ok": result["ok"], "seconds": result["seconds"], "failed_stage": report.get("failed_stage", ""),
               "stages": {s["stage"]: s["seconds"] for s in report.get("stages", [])}}
        if not result["ok"]:
            row["message"] = result.get("message", "")
        if os.path.exists(p("optimized.vtp")):
            row.update(labeling_row(polycube, p("optimized.vtp"), p("loops.vtp")))
            lab = report.get("labeling", {})
            row.update({"generations": lab.get("optimizer_generations"), "changed_triangles": lab.get("changed_triangles"),
                        "fidelity": lab.get("fidelity")})
        hexes = report.get("hexes")
        if hexes:
            row.update({"hexes": hexes["count"], "min_sj": hexes["min_scaled_jacobian"],
                        "mean_sj": hexes["mean_scaled_jacobian"], "inverted_hexes": hexes["inverted"]})
        entry[mode] = row
        log("  %s" % ("meshed" if result["ok"] else "failed in %s: %s" % (row["failed_stage"], row.get("message", ""))))
    return entry


def yes(v):
    return "" if v is None else ("yes" if v else "no")


def table(entries, info):
    lines = ["| model | triangles | labeling | theorem | traditional | Ev | Evocube score | charts | V3 / V5 / V6 (V6 4-, 6-conn.) | T2 / T4 | opposite-label edges | fidelity | changed triangles | hexes | min / mean SJ | result |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for e in entries:
        for key, title in (("graph_cut", "graph cut"), ("enhanced", "optimised, enhanced"),
                           ("traditional", "optimised, traditional")):
            r = e.get(key)
            if r is None:
                continue
            corners = "%s / %s / %s (%s, %s)" % (r.get("nV3"), r.get("nV5"), r.get("nV6"),
                                                 r.get("nV6Connectivity4"), r.get("nV6Connectivity6")) if "nV3" in r else ""
            turns = "%s / %s" % (r["T2"], r["T4"]) if r.get("T2") is not None else ""
            fid = "%.4f" % r["fidelity"] if r.get("fidelity") is not None else ""
            sj = "%.3f / %.3f" % (r["min_sj"], r["mean_sj"]) if "min_sj" in r else ""
            if key == "graph_cut":
                result = ""
            elif r["ok"]:
                result = "meshed"
            else:
                msg = r.get("message", "").replace("polycube: error: ", "").replace("|", "/")
                result = "fails in %s: %s" % (r["failed_stage"], msg[:220] + ("..." if len(msg) > 220 else ""))
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                e["model"], r.get("triangles", ""), title, yes(r.get("EnhancedValid")), yes(r.get("TraditionalValid")),
                "" if r.get("ValidityEnergy") is None else r["ValidityEnergy"], r.get("InvalidityScore", ""),
                r.get("NumberOfCharts", ""), corners, turns, r.get("opposite_label_edges", ""), fid,
                "" if r.get("changed_triangles") is None else r["changed_triangles"], r.get("hexes", ""), sj, result))
    lines += ["", "Regenerated by `bash scripts/solvable-space-study.sh`; machine: %s (other jobs were running;"
              " times are not the point of this table)." % bench.machine_line(info),
              "Optimiser defaults (seed 1, at most 300 generations); coarse_bracket is remeshed first."]
    return "\n".join(lines) + "\n"


def plot(entries, path):
    """Two panels per model: the theorem's validity energy Ev of the graph cut and of each mode's
    result (0 = valid; the traditional criterion's own score beside it), and min / mean scaled
    Jacobian of the hex mesh where the mode meshed. Returns False without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    names = [e["model"] for e in entries]
    keys = (("graph_cut", "graph cut", "0.6"), ("enhanced", "optimised, enhanced", "C0"),
            ("traditional", "optimised, traditional", "C1"))
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    width = 0.26
    for j, (key, title, color) in enumerate(keys):
        xs = [i + (j - 1) * width for i in range(len(names))]
        ev = [(e.get(key) or {}).get("ValidityEnergy") for e in entries]
        top.bar(xs, [v if v is not None else 0 for v in ev], width, color=color, label=title)
        for x, v in zip(xs, ev):
            if v == 0:
                top.text(x, 0.3, "valid", ha="center", va="bottom", rotation=90, fontsize=7)
        if key != "graph_cut":
            for x, e in zip(xs, entries):
                r = e.get(key) or {}
                if "min_sj" in r:
                    bottom.plot([x, x], [r["min_sj"], r["mean_sj"]], color=color, linewidth=3)
                    bottom.plot([x], [r["mean_sj"]], "o", color=color)
                else:
                    bottom.text(x, 0.05, "not meshed", ha="center", va="bottom", rotation=90, fontsize=7, color=color)
    top.set_ylabel("Ev by the theorem (0 = valid)")
    top.legend(fontsize=8)
    top.set_title("Traditional criterion against the validity theorem")
    bottom.axhline(0.0, color="black", linewidth=0.5)
    bottom.set_ylabel("scaled Jacobian (min to mean)")
    bottom.set_xticks(range(len(names)))
    bottom.set_xticklabels(names)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def write_plots(entries, output, update_doc):
    paths = [os.path.join(output, "solvable_space.png")]
    if update_doc:
        paths.append(os.path.join(os.path.dirname(os.path.abspath(update_doc)), "images", "results", "solvable_space.png"))
    for path in paths:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        if plot(entries, path):
            print("plot: " + path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=bench.default_build())
    parser.add_argument("--data", default=os.path.join(HERE, "Data"))
    parser.add_argument("--models", default="")
    parser.add_argument("--output", default=os.path.join(HERE, "bench-out"))
    parser.add_argument("--update-doc", default="", help="Markdown file whose study section is replaced")
    parser.add_argument("--timeout", type=float, default=3600)
    parser.add_argument("--from-json", default="", help="re-render the table of an earlier solvable_space.json")
    args = parser.parse_args()
    if args.from_json:
        with open(args.from_json) as f:
            earlier = json.load(f)
        text = table(earlier["models"], earlier["machine"])
        print(text)
        if args.update_doc:
            bench.replace_section(args.update_doc, "solvable-space-study", text)
        write_plots(earlier["models"], args.output, args.update_doc)
        return
    polycube = os.path.join(args.build, "bin", "polycube")
    if not os.access(polycube, os.X_OK):
        sys.exit("solvable-space-study: no %s (build first)" % polycube)
    info = bench.machine()
    print("machine: " + bench.machine_line(info), flush=True)
    work = os.path.join(args.output, "solvable_space")
    os.makedirs(work, exist_ok=True)
    entries = [study_model(polycube, m, work, ("enhanced", "traditional"), args.timeout,
                           lambda t: print(t, flush=True))
               for m in bench.models_in(args.data, [m for m in args.models.split(",") if m])]
    info["load_average_end"] = list(os.getloadavg())
    with open(os.path.join(args.output, "solvable_space.json"), "w") as f:
        json.dump({"machine": info, "models": entries}, f, indent=1)
    text = table(entries, info)
    with open(os.path.join(args.output, "solvable_space.md"), "w") as f:
        f.write(text)
    print(text)
    if args.update_doc:
        bench.replace_section(args.update_doc, "solvable-space-study", text)
        print("updated " + args.update_doc)
    write_plots(entries, args.output, args.update_doc)


if __name__ == "__main__":
    main()
