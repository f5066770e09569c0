"""Benchmarks the pipeline stage by stage: wall time and peak memory per stage command.

Each stage runs as its own `polycube` process under /usr/bin/time, so a stage's figures include
process start-up and reading/writing its files (a `polycube run` keeps everything in memory;
its in-process seconds are in its report). Median of N runs per model and stage. The hex
extraction also runs a second time on the same map at 12,000 target hexes (stage extract_fine),
so every model is measured at two scales.

    /usr/bin/python3 scripts/bench-pipeline.py [--build DIR] [--runs N] [--models a,b]
        [--output DIR] [--plots DIR] [--update-doc Documentation/results.md] [--from-json JSON]

Writes OUTPUT/pipeline_bench.csv, OUTPUT/pipeline_bench.json and, with matplotlib,
PLOTS/pipeline_time.png and PLOTS/pipeline_memory.png. Functions here are also used by
scripts/scaling-study.py and scripts/solvable-space-study.py.
"""
import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TIME = "/usr/bin/time"
# Models that are CAD exports with long thin triangles get remeshed first (as `run --remesh`).
REMESH_MODELS = {"coarse_bracket"}


def default_build():
    return os.environ.get("POLYCUBE_BUILD_DIR", os.path.join(HERE, "build"))


def machine():
    """One line naming the machine and how busy it is right now."""
    cpu = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    memory = 0
    try:
        with open("/proc/meminfo") as f:
            memory = int(f.readline().split()[1]) / 2 ** 20
    except (OSError, ValueError, IndexError):
        pass
    return {"cores": os.cpu_count(), "cpu": cpu, "memory_gib": round(memory, 1),
            "system": platform.platform(), "load_average": list(os.getloadavg())}


def machine_line(info):
    return "%d cores (%s), %.0f GiB, %s; load average %.1f at start" % (
        info["cores"], info["cpu"], info["memory_gib"], info["system"], info["load_average"][0])


def timed(command, timeout=None):
    """Runs command under /usr/bin/time. Returns (exit code, wall s, peak RSS MiB, stdout, stderr)."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as timing:
        start = time.monotonic()
        try:
            proc = subprocess.run([TIME, "-f", "%e %M", "-o", timing.name] + command,
                                  capture_output=True, text=True, timeout=timeout)
            code, out, err = proc.returncode, proc.stdout, proc.stderr
        except subprocess.TimeoutExpired as e:
            code, out, err = -1, e.stdout or "", "timed out after %g s" % timeout
            if isinstance(out, bytes):
                out = out.decode(errors="replace")
        wall = time.monotonic() - start
        rss = float("nan")
        fields = timing.read().split()
        # /usr/bin/time writes "Command exited with non-zero status N" before the figures.
        if len(fields) >= 2:
            try:
                wall, rss = float(fields[-2]), int(fields[-1]) / 1024.0
            except ValueError:
                pass
    return code, wall, rss, out, err


def error_message(out, err):
    """The first error line a failed command printed (the project's messages are one line)."""
    for line in (err + "\n" + out).splitlines():
        if "error" in line.lower() or "refus" in line.lower() or "fail" in line.lower():
            return line.strip().replace("polycube: error: ", "", 1)
    lines = [l.strip() for l in (err + "\n" + out).splitlines() if l.strip()]
    return lines[-1] if lines else "no message"


def stage_commands(polycube, model, work, extra=None):
    """The stage commands of one model in order: (stage, argv, exit codes that count as success)."""
    extra = extra or {}
    name = os.path.splitext(os.path.basename(model))[0]
    p = lambda suffix: os.path.join(work, name + "_" + suffix)
    commands = []
    surface = model
    if name in REMESH_MODELS or extra.get("remesh"):
        commands.append(("remesh", [polycube, "remesh", model, "-o", p("remeshed.vtp")], (0,)))
        surface = p("remeshed.vtp")
    commands += [
        ("label", [polycube, "label", surface, "-o", p("labeled.vtp")], (0,)),
        # optimize exits 3 when no valid labeling was found: the stage ran, the next one refuses.
        ("optimize", [polycube, "optimize", p("labeled.vtp"), "-o", p("optimized.vtp")]
         + extra.get("optimize", []), (0, 3)),
        ("classify", [polycube, "validate", p("optimized.vtp"), "--json"], (0, 3)),
        ("deform", [polycube, "deform", p("optimized.vtp"), "-o", p("tets.vtu")], (0,)),
        # extract exits 3 when the mesh is written but fails a quality gate: the stage ran, the
        # figures say how far off the mesh is.
        ("extract", [polycube, "extract", p("tets.vtu"), "-o", p("hexes.vtu")], (0, 3)),
        # The same map at a second, finer scale.
        ("extract_fine", [polycube, "extract", p("tets.vtu"), "-o", p("hexes_fine.vtu"), "--hexes", str(FINE_HEXES)],
         (0, 3)),
    ]
    return commands


def run_stages(polycube, model, work, extra=None, timeout=None, log=print):
    """Runs every stage of one model once; stops at the first failing stage."""
    results = []
    for stage, command, success_codes in stage_commands(polycube, model, work, extra):
        code, wall, rss, out, err = timed(command, timeout)
        ok = code in success_codes
        entry = {"stage": stage, "seconds": wall, "peak_rss_mib": rss, "exit_code": code, "ok": ok}
        if not ok:
            entry["message"] = error_message(out, err)
        if stage == "optimize":
            entry["valid"] = code == 0
        if stage.startswith("extract"):
            entry["passes_gates"] = code == 0
        counted = re.search(r"labeled (\d+) triangles", out) if stage == "label" else None
        if counted:
            entry["triangles"] = int(counted.group(1))
        quality = re.search(r"extracted (\d+) hexes: scaled Jacobian min (\S+) mean (\S+), (\d+) inverted, "
                            r"Hausdorff (\S+)% of the diagonal", out) if stage.startswith("extract") else None
        if quality:
            entry.update({"hexes": int(quality.group(1)), "min_sj": float(quality.group(2)),
                          "mean_sj": float(quality.group(3)), "inverted_hexes": int(quality.group(4)),
                          "hausdorff_percent": float(quality.group(5))})
        results.append(entry)
        log("    %-8s %s %7.2f s %7.1f MiB%s" % (stage, "ok  " if ok else "FAIL", wall, rss,
                                                 "" if ok else "  " + entry["message"]))
        if not ok:
            break
    return results


def run_pipeline(polycube, model, work, extra=None, timeout=None):
    """One `polycube run` under /usr/bin/time: its report (in-process seconds per stage) plus the
    process's wall time and peak RSS."""
    name = os.path.splitext(os.path.basename(model))[0]
    command = [polycube, "run", model, "-o", work] + (extra or [])
    if name in REMESH_MODELS:
        command.append("--remesh")
    code, wall, rss, out, err = timed(command, timeout)
    report = {}
    try:
        with open(os.path.join(work, name + "_report.json")) as f:
            report = json.load(f)
    except (OSError, ValueError):
        pass
    result = {"exit_code": code, "seconds": wall, "peak_rss_mib": rss, "report": report,
              "ok": code == 0 and report.get("ok", False)}
    if not result["ok"]:
        result["message"] = error_message(out, err)
    return result


def models_in(data, names=None):
    found = sorted(os.path.join(data, f) for f in os.listdir(data)
                   if f.endswith(".obj") or f == "coarse_bracket.stl")
    if names:
        wanted = set(names)
        found = [m for m in found if os.path.splitext(os.path.basename(m))[0] in wanted]
    return found


def summarise(runs, pipelines=()):
    """Median per stage over runs (only runs that reached the stage count); with the `polycube
    run` results, also the median in-process seconds of each stage."""
    stages = []
    for run in runs:
        for entry in run:
            if entry["stage"] not in stages:
                stages.append(entry["stage"])
    summary = []
    for stage in stages:
        entries = [e for run in runs for e in run if e["stage"] == stage]
        ok = [e for e in entries if e["ok"]]
        row = {"stage": stage, "runs": len(entries), "ok_runs": len(ok),
               "median_seconds": statistics.median(e["seconds"] for e in entries),
               "median_peak_rss_mib": statistics.median(e["peak_rss_mib"] for e in entries)}
        inside = [e["seconds"] for p in pipelines for e in p["report"].get("stages", []) if e["stage"] == stage]
        if inside:
            row["median_in_process_seconds"] = statistics.median(inside)
        failed = [e["message"] for e in entries if not e["ok"]]
        if failed:
            row["message"] = failed[0]
        summary.append(row)
    return summary


def replace_section(path, key, text):
    """Replaces the text between <!-- key:begin --> and <!-- key:end --> of a Markdown file
    (appends both markers if absent)."""
    begin, end = "<!-- %s:begin -->" % key, "<!-- %s:end -->" % key
    with open(path) as f:
        doc = f.read()
    block = begin + "\n" + text + end
    if begin in doc and end in doc:
        doc = doc[:doc.index(begin)] + block + doc[doc.index(end) + len(end):]
    else:
        doc = doc.rstrip("\n") + "\n\n" + block + "\n"
    with open(path, "w") as f:
        f.write(doc)


FINE_HEXES = 12000


def scales_table(report):
    """Per model: the extraction at the default (3000) and the fine target hex count, as own
    processes on the same map (median seconds and peak RSS; quality of the first run)."""
    lines = ["| model | target hexes | hexes | min / mean SJ | inverted | Hausdorff / diag | extract wall, own process (s) | extract peak RSS (MiB) | whole pipeline to this scale (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for m in report["models"]:
        by_stage = {r["stage"]: r for r in m["median"]}
        before = sum(by_stage[s]["median_seconds"] for s in ("remesh", "label", "optimize", "classify", "deform") if s in by_stage)
        for stage, target in (("extract", 3000), ("extract_fine", FINE_HEXES)):
            r = by_stage.get(stage)
            first = next((e for run in m["runs"] for e in run if e["stage"] == stage and "hexes" in e), None)
            if r is None or first is None:
                continue
            lines.append("| %s | %d | %d | %.3f / %.3f | %d | %.2f %% | %.2f | %.0f | %.2f |" % (
                m["model"], target, first["hexes"], first["min_sj"], first["mean_sj"], first["inverted_hexes"],
                first["hausdorff_percent"], r["median_seconds"], r["median_peak_rss_mib"], before + r["median_seconds"]))
    lines += ["", "Each stage as its own `polycube` process (includes reading and writing its files); the last column"
              " adds the medians of the stages before extraction, also as own processes."]
    return "\n".join(lines) + "\n"


def summary_table(report):
    """One row per model: in-process seconds per stage (median), the whole run, peak memory."""
    stages = ["remesh", "label", "optimize", "classify", "deform", "extract"]
    lines = ["| model | triangles | " + " | ".join(stages) + " | whole `run` wall (s) | peak RSS of `run` (MiB) | largest stage RSS (MiB) | result |",
             "|---" * (len(stages) + 6) + "|"]
    for m in report["models"]:
        by_stage = {r["stage"]: r for r in m["median"]}
        cells = []
        for stage in stages:
            r = by_stage.get(stage)
            if r is None:
                cells.append("")
            elif r.get("median_in_process_seconds") is None:
                cells.append("%.2f*" % r["median_seconds"])
            else:
                cells.append("%.3f%s" % (r["median_in_process_seconds"], "" if r["ok_runs"] == r["runs"] else " (failed)"))
        pipe = m.get("pipeline_median", {})
        triangles = next((e["triangles"] for run in m["runs"] for e in run if e.get("triangles")), "")
        failed = [r for r in m["median"] if r["ok_runs"] < r["runs"]]
        result = "meshed" if not failed else "fails in %s: %s" % (failed[0]["stage"], failed[0].get("message", "")[:160])
        lines.append("| %s | %s | %s | %s | %.0f | %.0f | %s |" % (
            m["model"], triangles, " | ".join(cells), "%.2f" % pipe["seconds"] if pipe else "",
            pipe.get("peak_rss_mib", float("nan")), max(r["median_peak_rss_mib"] for r in m["median"]),
            result.replace("polycube: error: ", "").replace("|", "/")))
    info = report["machine"]
    lines += ["", "Median of %d runs; stage columns: seconds inside `polycube run` (from its report). Machine: %s,"
              " load average %.1f-%.1f while measuring (shared with other jobs). Process start-up: %.2f s, %.0f MiB."
              % (report["runs"], machine_line(info), info["load_average"][0], info.get("load_average_end", [0])[0],
                 report["startup"]["seconds"], report["startup"]["peak_rss_mib"])]
    return "\n".join(lines) + "\n"


def plot_bars(rows, path, panels, title, baseline=None):
    """Grouped bars per model and stage, one panel per (key, y label); a red x marks a stage that
    failed in some run. Returns False without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    models = []
    for r in rows:
        if r["model"] not in models:
            models.append(r["model"])
    stages = ["remesh", "label", "optimize", "classify", "deform", "extract"]
    stages = [s for s in stages if any(r["stage"] == s for r in rows)]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8.5, 3.6 * len(panels)), squeeze=False)
    width = 0.8 / len(stages)
    for ax, (key, ylabel, log) in zip(axes[:, 0], panels):
        for j, stage in enumerate(stages):
            xs, values, failed = [], [], []
            for i, m in enumerate(models):
                match = [r for r in rows if r["model"] == m and r["stage"] == stage and r.get(key) is not None]
                if not match:
                    continue
                xs.append(i - 0.4 + width * (j + 0.5))
                values.append(max(match[0][key], 1e-4))
                failed.append(match[0]["ok_runs"] < match[0]["runs"])
            ax.bar(xs, values, width, label=stage, color="C%d" % j)
            for x, v, f in zip(xs, values, failed):
                if f:
                    ax.text(x, v, "x", ha="center", va="bottom", color="red", fontsize=13, fontweight="bold")
        ax.set_xticks(range(len(models)))
        ax.set_xticklabels(models)
        ax.set_ylabel(ylabel)
        if log:
            ax.set_yscale("log")
        ax.grid(axis="y", alpha=0.3)
        if baseline:
            ax.axhline(baseline[0], color="gray", linestyle="--", linewidth=1)
            ax.text(len(models) - 0.5, baseline[0], baseline[1], ha="right", va="bottom", fontsize=7, color="gray")
    axes[0, 0].set_title(title, fontsize=8)
    axes[0, 0].legend(fontsize=8, ncol=6, loc="upper left")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=default_build(), help="build tree (bin/polycube)")
    parser.add_argument("--data", default=os.path.join(HERE, "Data"))
    parser.add_argument("--runs", type=int, default=3, help="runs per model (median)")
    parser.add_argument("--models", default="", help="comma-separated model names (default: all)")
    parser.add_argument("--output", default=os.path.join(HERE, "bench-out"), help="CSV/JSON folder")
    parser.add_argument("--plots", default="", help="PNG folder (default: OUTPUT)")
    parser.add_argument("--timeout", type=float, default=1800, help="seconds per stage command")
    parser.add_argument("--update-doc", default="", help="Markdown file whose pipeline-bench section is replaced")
    parser.add_argument("--no-run", action="store_true",
                        help="skip the `polycube run` per run (in-process stage seconds, pipeline peak RSS)")
    parser.add_argument("--from-json", default="", help="re-render the table of an earlier pipeline_bench.json")
    args = parser.parse_args()
    if args.from_json:
        with open(args.from_json) as f:
            earlier = json.load(f)
        text, scales = summary_table(earlier), scales_table(earlier)
        print(text)
        print(scales)
        if args.update_doc:
            replace_section(args.update_doc, "pipeline-bench", text)
            replace_section(args.update_doc, "pipeline-bench-scales", scales)
        return
    polycube = os.path.join(args.build, "bin", "polycube")
    if not os.access(polycube, os.X_OK):
        sys.exit("bench-pipeline: no %s (build first)" % polycube)
    if not os.access(TIME, os.X_OK):
        sys.exit("bench-pipeline: needs %s (Debian package 'time')" % TIME)
    models = models_in(args.data, [m for m in args.models.split(",") if m])
    info = machine()
    print("machine: " + machine_line(info))
    os.makedirs(args.output, exist_ok=True)
    code, wall, rss, _, _ = timed([polycube, "--help"])
    startup = {"seconds": wall, "peak_rss_mib": rss}
    print("process start-up (polycube --help): %.2f s, %.1f MiB" % (wall, rss))
    report = {"machine": info, "runs": args.runs, "startup": startup, "models": []}
    rows = []
    pipeline_rows = []
    for model in models:
        name = os.path.splitext(os.path.basename(model))[0]
        runs, pipelines = [], []
        for run in range(args.runs):
            print("%s run %d/%d" % (name, run + 1, args.runs))
            with tempfile.TemporaryDirectory(prefix="bench-pipeline-") as work:
                runs.append(run_stages(polycube, model, work, timeout=args.timeout))
            if not args.no_run:
                with tempfile.TemporaryDirectory(prefix="bench-pipeline-run-") as work:
                    pipelines.append(run_pipeline(polycube, model, work, timeout=args.timeout))
                p = pipelines[-1]
                print("    run      %s %7.2f s %7.1f MiB%s" % ("ok  " if p["ok"] else "FAIL", p["seconds"], p["peak_rss_mib"],
                                                              "" if p["ok"] else "  failed stage " + p["report"].get("failed_stage", "?")))
        summary = summarise(runs, pipelines)
        entry = {"model": name, "file": os.path.basename(model), "runs": runs, "median": summary}
        if pipelines:
            entry["pipeline_runs"] = pipelines
            entry["pipeline_median"] = {
                "seconds": statistics.median(p["seconds"] for p in pipelines),
                "peak_rss_mib": statistics.median(p["peak_rss_mib"] for p in pipelines),
                "ok_runs": sum(p["ok"] for p in pipelines), "runs": len(pipelines),
                "failed_stage": next((p["report"].get("failed_stage", "?") for p in pipelines if not p["ok"]), "")}
            pipeline_rows.append(dict(entry["pipeline_median"], model=name))
        report["models"].append(entry)
        for row in summary:
            rows.append(dict(row, model=name))
    info["load_average_end"] = list(os.getloadavg())

    csv_path = os.path.join(args.output, "pipeline_bench.csv")
    with open(csv_path, "w") as f:
        f.write("model,stage,runs,ok_runs,median_seconds,median_peak_rss_mib,median_in_process_seconds,message\n")
        for r in rows:
            inside = r.get("median_in_process_seconds")
            f.write('%s,%s,%d,%d,%.3f,%.1f,%s,"%s"\n' % (r["model"], r["stage"], r["runs"], r["ok_runs"],
                                                          r["median_seconds"], r["median_peak_rss_mib"],
                                                          "" if inside is None else "%.3f" % inside,
                                                          r.get("message", "").replace('"', "'")))
        for r in pipeline_rows:
            f.write('%s,run,%d,%d,%.3f,%.1f,,"%s"\n' % (r["model"], r["runs"], r["ok_runs"], r["seconds"],
                                                         r["peak_rss_mib"], "failed stage " + r["failed_stage"] if r["failed_stage"] else ""))
    with open(os.path.join(args.output, "pipeline_bench.json"), "w") as f:
        json.dump(report, f, indent=1)
    plots = args.plots or args.output
    title = ("median of %d runs; red x: the stage failed (later stages not run)\n%d cores (%s) shared, load average %.1f-%.1f"
             % (args.runs, info["cores"], info["cpu"], info["load_average"][0], info["load_average_end"][0]))
    drawn = plot_bars(rows, os.path.join(plots, "pipeline_time.png"),
                      [("median_in_process_seconds", "seconds inside `polycube run`", True),
                       ("median_seconds", "wall s, stage as own process", True)], title)
    plot_bars(rows, os.path.join(plots, "pipeline_memory.png"),
              [("median_peak_rss_mib", "peak RSS of the stage process (MiB)", False)], title,
              (startup["peak_rss_mib"], "process start-up (polycube --help)"))
    print()
    print("| model | stage | ok runs | median wall, own process (s) | median in `run` (s) | median peak RSS (MiB) | failure |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        inside = r.get("median_in_process_seconds")
        print("| %s | %s | %d/%d | %.2f | %s | %.0f | %s |" % (
            r["model"], r["stage"], r["ok_runs"], r["runs"], r["median_seconds"],
            "" if inside is None else "%.3f" % inside, r["median_peak_rss_mib"], r.get("message", "")))
    for r in pipeline_rows:
        print("| %s | whole `run` | %d/%d | %.2f | | %.0f | %s |" % (
            r["model"], r["ok_runs"], r["runs"], r["seconds"], r["peak_rss_mib"],
            "failed stage " + r["failed_stage"] if r["failed_stage"] else ""))
    text = summary_table(report)
    scales = scales_table(report)
    with open(os.path.join(args.output, "pipeline_bench.md"), "w") as f:
        f.write(text + "\n" + scales)
    print()
    print(text)
    print(scales)
    if args.update_doc:
        replace_section(args.update_doc, "pipeline-bench", text)
        replace_section(args.update_doc, "pipeline-bench-scales", scales)
    print("\nwrote %s, pipeline_bench.json%s" % (csv_path, ", plots in " + plots if drawn else " (no matplotlib: no plots)"))


if __name__ == "__main__":
    main()
