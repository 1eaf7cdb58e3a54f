#!/usr/bin/env python3
"""The familiarity tables (docs/results.md, MODEL_CARD) from scripts/familiarity.sh's reports.

    python3 scripts/familiarity_table.py [docs/results/familiarity]

For each case: cost (mean ± ci95) of the baselines, the best tuned greedy of that case (the
margin sweep's best point: chosen in hindsight on the evaluated paths, the strongest simple
rule there is), the shipped paper-state ddqn, and each map policy at every familiarity level
K, with the oracle as the floor and K = 1 as a multiple of it.
"""
import json
import pathlib
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "docs/results/familiarity")
order = ["heldout-8-9", "train-0-7", "world-7-9-heldout", "world-7-9-train-paths",
         "jitter-1m-heldout", "jitter-1m-train", "jitter-3m-heldout", "fading-heldout",
         "smooth-heldout", "smooth-train"]
cases = [c for c in order if (root / c / "report.json").exists()]
cases += sorted(p.name for p in root.iterdir()
                if (p / "report.json").exists() and p.name not in cases)


def cell(stat):
    return f"{stat['mean']:.1f} ± {stat['ci95']:.1f}"


print("| case | episodes | greedy | greedy-tuned (6 dB) | best tuned greedy (hindsight) | mop "
      "| ddqn | map policy: K = 0 | K = 1 | K = 2 | K = 5 | oracle | K = 1 / oracle |")
print("|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|")
for c in cases:
    r = json.loads((root / c / "report.json").read_text())
    res = {x["policy"]: x for x in r["results"]}
    best = {}
    for f in r.get("frontier", []):
        if f["policy"] == "greedy" and (not best or f["cost"]["mean"] < best["cost"]["mean"]):
            best = f
    oracle = res.get("oracle", {}).get("cost", {}).get("mean")
    fam = {}
    for f in r.get("familiarity", []):
        fam.setdefault(f["policy"], {})[f["prior_flights"]] = f
    sc = r["scenario"]
    eps = f"{sc['episodes']} x {len(sc['paths'])} paths x {sc['worlds']} world(s)"
    g = lambda p: cell(res[p]["cost"]) if p in res else "-"
    bt = f"{cell(best['cost'])} ({best['value']:g} dB)" if best else "-"
    for policy, levels in sorted(fam.items()):
        ks = [cell(levels[k]["cost"]) if k in levels else "-" for k in (0, 1, 2, 5)]
        ratio = (f"{levels[1]['cost']['mean'] / oracle:.2f}x" if 1 in levels and oracle else "-")
        print(f"| {c} | {eps} | {g('greedy')} | {g('greedy-tuned')} | {bt} | {g('mop')} "
              f"| {g('ddqn')} | {policy}: {ks[0]} | {ks[1]} | {ks[2]} | {ks[3]} "
              f"| {oracle:.1f} | {ratio} |")
