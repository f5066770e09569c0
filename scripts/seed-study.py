"""Seed study: how much the end-to-end figures depend on the I-GA's random seed.

Runs `polycube run MODEL -o DIR --seed S` for every model and seed (every other option at its
default, retries included: a row gives the attempts made and the one kept, total the whole run)
and prints, per model, one row per seed and a summary of how many seeds meet each of
the quality targets (0 inverted hexes, mean scaled Jacobian >= 0.85, Hausdorff < 1 % of the
diagonal, whole pipeline < 30 s). Standard library only; run with Debian's Python:

    /usr/bin/python3 scripts/seed-study.py [--seeds 1,2,3,4,5] [--models spot,fandisk]
        [--build build] [--output bench-out/seeds] [--update-doc Documentation/results.md]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = ["fandisk", "spot", "rocker-arm", "mambo_B0"]


def run(polycube, model_path, out_dir, seed):
    os.makedirs(out_dir, exist_ok=True)
    proc = subprocess.run([polycube, "run", model_path, "-o", out_dir, "--seed", str(seed)],
                          capture_output=True, text=True)
    name = os.path.splitext(os.path.basename(model_path))[0]
    report = os.path.join(out_dir, name + "_report.json")
    if not os.path.exists(report):
        return {"ok": False, "error": (proc.stderr or proc.stdout).strip().splitlines()[-1:]}
    with open(report) as f:
        data = json.load(f)
    stages = {s["stage"]: s["seconds"] for s in data.get("stages", [])}
    hexes = data.get("hexes") or {}
    search = data.get("search") or {}
    return {
        "exit": proc.returncode,
        "attempts": len(search.get("attempts", [])) or 1,
        "best_attempt": search.get("best_attempt", 1),
        "change": (search.get("attempts") or [{}])[max(0, search.get("best_attempt", 1) - 1)].get("change", ""),
        "ok": bool(data.get("ok")) and bool(hexes),
        "total": data.get("total_seconds"),
        "deform": stages.get("deform"),
        "extract": stages.get("extract"),
        "map_valid": (data.get("map") or {}).get("valid"),
        "hexes": hexes.get("count"),
        "min": hexes.get("min_scaled_jacobian"),
        "mean": hexes.get("mean_scaled_jacobian"),
        "inverted": hexes.get("inverted"),
        "hausdorff": hexes.get("relative_hausdorff"),
        "padded": ("selective" if hexes.get("padded_selectively") else "yes") if hexes.get("padded") else "no",
    }


def meets(r):
    if not r["ok"]:
        return {"inverted": False, "mean": False, "hausdorff": False, "time": False}
    return {
        "inverted": r["inverted"] == 0 and r["min"] > 0,
        "mean": r["mean"] >= 0.85,
        "hausdorff": r["hausdorff"] < 0.01,
        "time": r["total"] < 30.0,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="1,2,3,4,5")
    parser.add_argument("--models", default=",".join(MODELS))
    parser.add_argument("--build", default=os.environ.get("POLYCUBE_BUILD_DIR", os.path.join(HERE, "build")))
    parser.add_argument("--data", default=os.path.join(HERE, "Data"))
    parser.add_argument("--output", default=os.path.join(HERE, "bench-out", "seeds"))
    parser.add_argument("--update-doc", default="",
                        help="Markdown file whose <!-- seed-study:begin/end --> section is replaced")
    args = parser.parse_args()
    polycube = os.path.join(args.build, "bin", "polycube")
    if not os.access(polycube, os.X_OK):
        sys.exit("seed-study: no %s (build first)" % polycube)
    seeds = [int(s) for s in args.seeds.split(",") if s]
    models = [m for m in args.models.split(",") if m]
    load = os.getloadavg()[0]
    results = {}
    lines = ["| model | seed | exit | attempts (kept) | map | hexes | min / mean SJ | inverted | Hausdorff / diag | padded | "
             "deform (s) | extract (s) | total (s) |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    summary = ["| model | seeds | 0 inverted | mean >= 0.85 | Hausdorff < 1 % | total < 30 s | Hausdorff median (range) | total median (range) |",
               "|---|---|---|---|---|---|---|---|"]
    for model in models:
        path = os.path.join(args.data, model + ".obj")
        rows = []
        for seed in seeds:
            r = run(polycube, path, os.path.join(args.output, "%s_seed%d" % (model, seed)), seed)
            rows.append(r)
            if r["ok"]:
                line = "| %s | %d | %d | %d (%s) | %s | %d | %.3f / %.3f | %d | %.2f %% | %s | %.1f | %.1f | %.1f |" % (
                    model, seed, r["exit"], r["attempts"], r["change"], "injective" if r["map_valid"] else "not injective",
                    r["hexes"], r["min"], r["mean"], r["inverted"], 100 * r["hausdorff"], r["padded"],
                    r["deform"], r["extract"], r["total"])
            else:
                line = "| %s | %d | | | failed: %s | | | | | | | | |" % (model, seed, " ".join(r.get("error", [])))
            lines.append(line)
            print(line, flush=True)
        results[model] = rows
        ok = [r for r in rows if r["ok"]]
        counts = {k: sum(1 for r in rows if meets(r)[k]) for k in ("inverted", "mean", "hausdorff", "time")}
        if ok:
            h = [100 * r["hausdorff"] for r in ok]
            t = [r["total"] for r in ok]
            spread = "%.2f %% (%.2f-%.2f)" % (statistics.median(h), min(h), max(h))
            times = "%.1f s (%.1f-%.1f)" % (statistics.median(t), min(t), max(t))
        else:
            spread = times = "-"
        summary.append("| %s | %d | %d | %d | %d | %d | %s | %s |" % (
            model, len(rows), counts["inverted"], counts["mean"], counts["hausdorff"], counts["time"], spread, times))
    os.makedirs(args.output, exist_ok=True)
    with open(os.path.join(args.output, "seeds.json"), "w") as f:
        json.dump({"seeds": seeds, "load_at_start": load, "results": results}, f, indent=1)
    text = "\n".join(lines) + "\n\n" + "\n".join(summary) + "\n\nLoad average at start %.1f, at end %.1f.\n" % (
        load, os.getloadavg()[0])
    with open(os.path.join(args.output, "seeds.md"), "w") as f:
        f.write(text)
    if args.update_doc:
        with open(args.update_doc) as f:
            doc = f.read()
        begin, end = "<!-- seed-study:begin -->", "<!-- seed-study:end -->"
        if begin in doc and end in doc:
            doc = doc[:doc.index(begin) + len(begin)] + "\n" + text.strip() + "\n" + doc[doc.index(end):]
            with open(args.update_doc, "w") as f:
                f.write(doc)
        else:
            print("seed-study: no seed-study markers in %s" % args.update_doc, file=sys.stderr)
    print()
    print("\n".join(summary))
    print("wrote %s/seeds.md, seeds.json" % args.output)


if __name__ == "__main__":
    main()
