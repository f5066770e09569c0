"""Runs `polycube run` with every default on a set of models and tabulates how each ended.

    python3 scripts/corpus-study.py --polycube build/bin/polycube [--corpus DIR ...] [--models a,b]
        [--timeout SECONDS] [--out DIR] [--json FILE] [--markdown FILE] [--update-doc FILE]

Models: every .obj/.stl/.ply/.vtp of the --corpus folders (default: ../shared/data/corpus and
Data/). Each run gets --timeout seconds (default 900); the table gives its exit status (0: the
mesh passes the quality gates, 3: written but fails one, 1: a stage failed, "timeout", or the
signal that killed it), the gates, the hexes and their quality, the time and, when it failed,
the stage and the first error line. --update-doc replaces the text between the markers
<!-- corpus-study:begin --> and <!-- corpus-study:end --> of that file with the table. The exit
status is 1 when a run exits 0 with a mesh that fails a gate, crashes or times out, or when a
model of --expect-pass does not pass.
"""
import argparse
import datetime
import json
import os
import platform
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXTENSIONS = (".obj", ".stl", ".ply", ".vtp")
BEGIN, END = "<!-- corpus-study:begin -->", "<!-- corpus-study:end -->"


def first_error(text):
    for line in text.splitlines():
        if "error:" in line or "FAILS" in line:
            return line.replace("polycube: error: ", "").strip()
    return ""


def run_model(polycube, path, out, timeout, extra):
    name = os.path.splitext(os.path.basename(path))[0]
    folder = os.path.join(out, name)
    shutil.rmtree(folder, ignore_errors=True)  # no report of an earlier run may be read
    record = {"model": os.path.basename(path), "name": name}
    start = time.monotonic()
    try:
        proc = subprocess.run([polycube, "run", path, "-o", folder] + extra, capture_output=True, text=True,
                              timeout=timeout)
        record["exit"] = proc.returncode if proc.returncode >= 0 else "signal %d" % -proc.returncode
        text = proc.stdout + "\n" + proc.stderr
    except subprocess.TimeoutExpired as e:
        record["exit"] = "timeout"
        text = (e.stdout or b"").decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
    record["seconds"] = round(time.monotonic() - start, 1)
    report_path = os.path.join(folder, name + "_report.json")
    report = {}
    if os.path.exists(report_path):
        with open(report_path) as f:
            report = json.load(f)
    for line in text.splitlines():
        if line.startswith("polycube run ") and "cells)" in line:
            record["triangles"] = int(line.split("(")[1].split()[0])
    record["failed_stage"] = report.get("failed_stage", "")
    hexes = report.get("hexes", {})
    gates = report.get("quality_gates", {})
    record.update({"hexes": hexes.get("count"), "min_sj": hexes.get("min_scaled_jacobian"),
                   "mean_sj": hexes.get("mean_scaled_jacobian"), "inverted": hexes.get("inverted"),
                   "hausdorff_percent": None if hexes.get("relative_hausdorff") is None
                   else 100.0 * hexes["relative_hausdorff"],
                   "gates_passed": gates.get("passed"), "gate_failures": gates.get("failures", []),
                   "validity_energy": report.get("labeling", {}).get("validity_energy"),
                   "charts": report.get("labeling", {}).get("charts")})
    labeling = report.get("labeling", {})
    record["labeling"] = {key: labeling.get(key) for key in (
        "charts", "corners", "nV3", "nV5", "nV6", "nV6_3_connected", "nV6_4_connected", "nV6_6_connected",
        "validity_energy", "optimizer_generations", "optimizer_restarts", "optimizer_seconds", "distortion",
        "start_distortion", "proxy_triangles")}
    attempts = report.get("search", {}).get("attempts", [])
    record["attempts"] = len(attempts)
    record["attempts_without_valid_labeling"] = sum(
        1 for a in attempts if "not valid by the validity theorem" in a.get("message", ""))
    record["message"] = "; ".join(record["gate_failures"]) if record["gate_failures"] else first_error(text)
    return record


def fmt(value, spec):
    return "" if value is None else spec % value


def markdown(records, args):
    lines = ["| model | triangles | exit | quality gates | hexes | min / mean SJ | inverted | Hausdorff % | seconds | "
             "failed stage: message |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in records:
        gates = "" if r["gates_passed"] is None else ("pass" if r["gates_passed"] else "FAIL")
        quality = "" if r["min_sj"] is None else "%.3f / %.3f" % (r["min_sj"], r["mean_sj"])
        failure = (r["failed_stage"] + ": " if r["failed_stage"] else "") + r["message"]
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["model"], fmt(r.get("triangles"), "%d"), r["exit"], gates, fmt(r["hexes"], "%d"), quality,
            fmt(r["inverted"], "%d"), fmt(r["hausdorff_percent"], "%.2f"), fmt(r["seconds"], "%.1f"),
            failure.replace("|", "/")[:220]))
    passed = sum(1 for r in records if r["exit"] == 0)
    lines += ["", "%d of %d models pass both gates with exit 0; every other run exits non-zero with its reason. "
              "Regenerate: `bash scripts/corpus-study.sh --update-doc Documentation/results.md` (%s, %s, %d cores, %s)."
              % (passed, len(records), datetime.date.today().isoformat(),
                 "time budget %s" % ("%g s" % args.time_budget if args.time_budget else "automatic"),
                 os.cpu_count() or 0, platform.machine())]
    lines += ["", "The labeling of the attempt kept (`report.json`, `labeling`): charts, corners by kind (V6 by "
              "the connectivity of its charts), validity energy, the I-GA's generations and restarts, its seconds "
              "and the distortion Ew of its start (the graph cut) and of its result; then the attempts and how many of them ended without a "
              "labeling valid by the theorem.", "",
              "| model | charts | corners | V3 / V5 / V6 (3-, 4-, 6-connected) | Ev | generations | restarts | "
              "optimize (s) | Ew before → after | attempts | without a valid labeling |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in records:
        g = r.get("labeling", {})
        if g.get("charts") is None:
            lines.append("| %s | | | | | | | | | %s | %s |" % (r["model"], r.get("attempts", ""),
                                                             r.get("attempts_without_valid_labeling", "")))
            continue
        corners = "%s / %s / %s (%s, %s, %s)" % (g["nV3"], g["nV5"], g["nV6"], g["nV6_3_connected"],
                                                g["nV6_4_connected"], g["nV6_6_connected"])
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["model"], g["charts"], g["corners"], corners, g["validity_energy"], g["optimizer_generations"],
            g["optimizer_restarts"], fmt(g["optimizer_seconds"], "%.1f"),
            "%s → %s" % (fmt(g.get("start_distortion"), "%.3f"), fmt(g["distortion"], "%.3f")),
            r["attempts"], r["attempts_without_valid_labeling"]))
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--polycube", default=os.path.join(HERE, "build", "bin", "polycube"))
    parser.add_argument("--corpus", action="append",
                        help="folder of models (repeatable; default ../shared/data/corpus and Data)")
    parser.add_argument("--models", help="comma-separated file names to run (default: all)")
    parser.add_argument("--timeout", type=float, default=900, help="seconds after which a run is killed")
    parser.add_argument("--time-budget", type=float, help="polycube run --time-budget (default: its own)")
    parser.add_argument("--out", default=os.path.join(HERE, "build", "corpus-study"))
    parser.add_argument("--expect-pass", default="",
                        help="comma-separated models that must pass both gates (exit 0), for tests")
    parser.add_argument("--json")
    parser.add_argument("--markdown")
    parser.add_argument("--update-doc")
    args = parser.parse_args()
    folders = args.corpus or [os.path.join(HERE, "..", "shared", "data", "corpus"), os.path.join(HERE, "Data")]
    wanted = set(args.models.split(",")) if args.models else None
    paths = []
    for folder in folders:
        if not os.path.isdir(folder):
            continue
        for file in sorted(os.listdir(folder)):
            if file.lower().endswith(EXTENSIONS) and (wanted is None or file in wanted):
                paths.append(os.path.join(folder, file))
    records = []
    for path in paths:
        extra = ["--time-budget", "%g" % args.time_budget] if args.time_budget else []
        record = run_model(args.polycube, path, args.out, args.timeout, extra)
        print("%-26s exit %-8s %6.1f s  %s" % (record["model"], record["exit"], record["seconds"],
                                               record["message"][:150]), flush=True)
        records.append(record)
    table = markdown(records, args)
    print(table)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(records, f, indent=1)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(table + "\n")
    if args.update_doc:
        text = open(args.update_doc).read()
        if BEGIN in text and END in text:
            head, rest = text.split(BEGIN, 1)
            _, tail = rest.split(END, 1)
            with open(args.update_doc, "w") as f:
                f.write(head + BEGIN + "\n" + table + "\n" + END + tail)
        else:
            print("corpus-study: no markers in %s" % args.update_doc, file=sys.stderr)
    # A run that exits 0 must pass the gates; anything else (crash, hang) is the study's failure.
    bad = [r for r in records if r["exit"] == 0 and not r["gates_passed"]]
    crashed = [r for r in records if isinstance(r["exit"], str)]
    expected = [m for m in args.expect_pass.split(",") if m]
    missed = [r for r in records if r["model"] in expected and r["exit"] != 0]
    for r in bad:
        print("FAILED: %s exits 0 with a mesh that fails a gate" % r["model"])
    for r in crashed:
        print("FAILED: %s ended by %s" % (r["model"], r["exit"]))
    for r in missed:
        print("FAILED: %s should pass both gates (exit %s: %s)" % (r["model"], r["exit"], r["message"]))
    sys.exit(1 if bad or crashed or missed else 0)


if __name__ == "__main__":
    main()
