"""Option study: what one `polycube run` option changes, paired run by run.

Runs `polycube run MODEL -o DIR --seed S` with every default (A) and with the given extra
arguments (B) for every model and seed, and prints one row per pair (exit status, hexes, min /
mean scaled Jacobian, needle hexes -- edge ratio above 100 --, Hausdorff distance, seconds) and
a summary: in how many pairs B's figure is better, worse or the same. Standard library only;
run with Debian's Python:

    /usr/bin/python3 scripts/option-study.py --option "--collapse-thin-layers on"
        [--seeds 1,2,3,4,5] [--models fandisk,spot] [--build build] [--output bench-out/option]
        [--markdown FILE]
"""
import argparse
import json
import os
import shlex
import subprocess
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = ["fandisk", "spot", "rocker-arm", "mambo_B0"]
# Figure, its report key, and whether larger is better.
FIGURES = [("min SJ", "min_scaled_jacobian", True), ("mean SJ", "mean_scaled_jacobian", True),
           ("needle hexes", "needle_hexes", False), ("Hausdorff", "relative_hausdorff", False)]


def run(polycube, model_path, out_dir, seed, extra, labeling_keys=()):
    """`polycube run` of one model and seed: exit status, seconds and the mesh's FIGURES from its
    report, and the report's labeling entries named in labeling_keys (hexes None: no mesh)."""
    os.makedirs(out_dir, exist_ok=True)
    proc = subprocess.run([polycube, "run", model_path, "-o", out_dir, "--seed", str(seed)] + extra,
                          capture_output=True, text=True)
    name = os.path.splitext(os.path.basename(model_path))[0]
    report = os.path.join(out_dir, name + "_report.json")
    if not os.path.exists(report):
        return {"exit": proc.returncode, "hexes": None}
    with open(report) as f:
        data = json.load(f)
    hexes = data.get("hexes") or {}
    row = {"exit": proc.returncode, "seconds": data.get("total_seconds"), "hexes": hexes.get("count")}
    for _, key, _ in FIGURES:
        row[key] = hexes.get(key)
    labeling = data.get("labeling") or {}
    for key in labeling_keys:
        row[key] = labeling.get(key)
    return row


def better_worse(values, larger):
    """Of (a, b) pairs of one figure, how many have b better and how many b worse than a."""
    changed = [(a, b) for a, b in values if abs(b - a) > 1e-9]
    better = sum(1 for a, b in changed if (b > a) == larger)
    return better, len(changed) - better


def cell(r):
    if r["hexes"] is None:
        return "exit %d, no mesh | | | | |" % r["exit"]
    return "%d | %d | %.3f / %.3f | %d | %.2f %% | %.1f" % (
        r["exit"], r["hexes"], r["min_scaled_jacobian"], r["mean_scaled_jacobian"], r["needle_hexes"],
        100 * r["relative_hausdorff"], r["seconds"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--option", required=True, help="the extra arguments of B, one string")
    parser.add_argument("--seeds", default="1,2,3,4,5")
    parser.add_argument("--models", default=",".join(MODELS))
    parser.add_argument("--build", default=os.environ.get("POLYCUBE_BUILD_DIR", os.path.join(HERE, "build")))
    parser.add_argument("--data", default=os.path.join(HERE, "Data"))
    parser.add_argument("--output", default=os.path.join(HERE, "bench-out", "option"))
    parser.add_argument("--markdown", default="")
    args = parser.parse_args()
    polycube = os.path.join(args.build, "bin", "polycube")
    if not os.access(polycube, os.X_OK):
        sys.exit("option-study: no %s (build first)" % polycube)
    extra = shlex.split(args.option)
    seeds = [int(s) for s in args.seeds.split(",") if s]
    lines = ["A: every default; B: `%s`." % args.option, "",
             "| model | seed | A: exit | hexes | min / mean SJ | needles | Hausdorff | s | B: exit | hexes | "
             "min / mean SJ | needles | Hausdorff | s |", "|---" * 14 + "|"]
    print("\n".join(lines), flush=True)
    pairs = []
    for model in [m for m in args.models.split(",") if m]:
        path = os.path.join(args.data, model + ".obj")
        for seed in seeds:
            a = run(polycube, path, os.path.join(args.output, "A", "%s_seed%d" % (model, seed)), seed, [])
            b = run(polycube, path, os.path.join(args.output, "B", "%s_seed%d" % (model, seed)), seed, extra)
            pairs.append((a, b))
            line = "| %s | %d | %s | %s |" % (model, seed, cell(a), cell(b))
            lines.append(line)
            print(line, flush=True)
    lines += ["", "| figure | B better | B worse | same |", "|---|---|---|---|"]
    for name, key, larger in FIGURES:
        both = [(a[key], b[key]) for a, b in pairs if a["hexes"] is not None and b["hexes"] is not None]
        better, worse = better_worse(both, larger)
        lines.append("| %s | %d | %d | %d |" % (name, better, worse, len(both) - better - worse))
    print("\n".join(lines[-(len(FIGURES) + 2):]))
    os.makedirs(args.output, exist_ok=True)
    with open(os.path.join(args.output, "pairs.json"), "w") as f:
        json.dump({"option": args.option, "seeds": seeds, "pairs": pairs}, f, indent=1)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
