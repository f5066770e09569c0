"""Weight study: several settings of `polycube run` side by side over models and seeds.

Each setting is a name and the extra arguments of `polycube run` (the first setting is the
reference, usually every default). For every model, seed and setting it runs
`polycube run MODEL -o DIR --seed S ARGS` and reads the report: exit status, the labeling kept
(validity energy, charts, corners, fidelity Ef, distortion Ew) and the mesh (hexes, min / mean
scaled Jacobian, Hausdorff distance). It prints one row per run and a summary per setting:
runs that pass the quality gates, medians, and, paired run by run against the reference, in how
many runs the minimum scaled Jacobian and the Hausdorff distance are better or worse.
Standard library only; run with Debian's Python:

    /usr/bin/python3 scripts/weight-study.py \\
        --setting "default=" --setting "w3 3=--fidelity-weight 3" \\
        [--models fandisk,spot] [--corpus cheburashka.obj,7-connected.stl] [--seeds 1,2,3]
        [--corpus-seeds 1] [--build build] [--output bench-out/weights] [--markdown FILE]
"""
import argparse
import importlib.util
import json
import os
import shlex
import statistics
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# One `polycube run` read off its report, and the paired count: option-study's.
_spec = importlib.util.spec_from_file_location("option_study", os.path.join(HERE, "scripts", "option-study.py"))
option_study = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(option_study)
MODELS = option_study.MODELS
LABELING = ("validity_energy", "charts", "corners", "fidelity", "distortion")


def run(polycube, model_path, out_dir, seed, extra):
    row = option_study.run(polycube, model_path, out_dir, seed, extra, LABELING)
    row["valid"] = row.get("validity_energy") == 0
    return row


def number(value, pattern):
    return "" if value is None else pattern % value


def cells(r):
    labeling = "%s | %s | %s | %s" % (number(r.get("validity_energy"), "%d"), number(r.get("charts"), "%d"),
                                      number(r.get("fidelity"), "%.3f"), number(r.get("distortion"), "%.3f"))
    if r["hexes"] is None:
        return "%d | %s | | | | %s" % (r["exit"], labeling, number(r.get("seconds"), "%.1f"))
    return "%d | %s | %d | %.3f / %.3f | %.2f %% | %.1f" % (
        r["exit"], labeling, r["hexes"], r["min_scaled_jacobian"], r["mean_scaled_jacobian"],
        100 * r["relative_hausdorff"], r["seconds"])


def median(values, pattern):
    values = [v for v in values if v is not None]
    return pattern % statistics.median(values) if values else ""


def paired(reference, rows, key, larger):
    values = [(a[key], b[key]) for a, b in zip(reference, rows) if a.get(key) is not None and b.get(key) is not None]
    return "%d / %d" % option_study.better_worse(values, larger)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--setting", action="append", required=True,
                        help="NAME=ARGS: a setting's name and its extra arguments of polycube run")
    parser.add_argument("--models", default=",".join(MODELS), help="bundled models (Data/NAME.obj)")
    parser.add_argument("--corpus", default="", help="files of the field corpus (../shared/data/corpus)")
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument("--corpus-seeds", default="1")
    parser.add_argument("--build", default=os.environ.get("POLYCUBE_BUILD_DIR", os.path.join(HERE, "build")))
    parser.add_argument("--data", default=os.path.join(HERE, "Data"))
    parser.add_argument("--corpus-dir", default=os.path.join(HERE, "..", "shared", "data", "corpus"))
    parser.add_argument("--output", default=os.path.join(HERE, "bench-out", "weights"))
    parser.add_argument("--markdown", default="")
    args = parser.parse_args()
    polycube = os.path.join(args.build, "bin", "polycube")
    if not os.access(polycube, os.X_OK):
        sys.exit("weight-study: no %s (build first)" % polycube)
    settings = []
    for text in args.setting:
        name, _, extra = text.partition("=")
        settings.append((name.strip(), shlex.split(extra)))
    seeds = [int(s) for s in args.seeds.split(",") if s]
    corpus_seeds = [int(s) for s in args.corpus_seeds.split(",") if s]
    cases = [(m, os.path.join(args.data, m + ".obj"), s) for m in args.models.split(",") if m for s in seeds]
    cases += [(os.path.splitext(c)[0], os.path.join(args.corpus_dir, c), s)
              for c in args.corpus.split(",") if c for s in corpus_seeds]

    lines = ["| model | seed | setting | exit | Ev | charts | Ef | Ew | hexes | min / mean SJ | Hausdorff | s |",
             "|---" * 12 + "|"]
    print("\n".join(lines), flush=True)
    results = {name: [] for name, _ in settings}
    for model, path, seed in cases:
        for name, extra in settings:
            out_dir = os.path.join(args.output, name.replace(" ", "_"), "%s_seed%d" % (model, seed))
            r = run(polycube, path, out_dir, seed, extra)
            results[name].append(r)
            line = "| %s | %d | %s | %s |" % (model, seed, name, cells(r))
            lines.append(line)
            print(line, flush=True)

    reference = results[settings[0][0]]
    summary = ["", "| setting | pass (exit 0) | valid labelings | median charts | median Ef | median Ew | "
               "median min SJ | median mean SJ | median Hausdorff | min SJ better / worse | "
               "Hausdorff better / worse | seconds (sum) |", "|---" * 12 + "|"]
    for name, _ in settings:
        rows = results[name]
        summary.append("| %s | %d of %d | %d | %s | %s | %s | %s | %s | %s | %s | %s | %.0f |" % (
            name, sum(1 for r in rows if r["exit"] == 0), len(rows), sum(1 for r in rows if r["valid"]),
            median([r.get("charts") for r in rows], "%.0f"), median([r.get("fidelity") for r in rows], "%.3f"),
            median([r.get("distortion") for r in rows], "%.3f"),
            median([r.get("min_scaled_jacobian") for r in rows], "%.3f"),
            median([r.get("mean_scaled_jacobian") for r in rows], "%.3f"),
            median([r.get("relative_hausdorff") and 100 * r["relative_hausdorff"] for r in rows], "%.2f %%"),
            paired(reference, rows, "min_scaled_jacobian", True),
            paired(reference, rows, "relative_hausdorff", False),
            sum(r.get("seconds") or 0 for r in rows)))
    lines += summary
    print("\n".join(summary))
    os.makedirs(args.output, exist_ok=True)
    with open(os.path.join(args.output, "results.json"), "w") as f:
        json.dump({"settings": [[n, e] for n, e in settings], "cases": [[m, s] for m, _, s in cases],
                   "results": results}, f, indent=1)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
