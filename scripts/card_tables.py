#!/usr/bin/env python3
"""Prints the Markdown tables of models/MODEL_CARD.md from evaluator and trainer JSON.

usage: card_tables.py eval REPORT.json            (held-out table, best tuned baselines)
       card_tables.py train MODELS_DIR/PRESET     (wall times, similarity)
Standard library only; a documentation helper, not part of the product.
"""
import json
import sys


def f(s, d=2):
    return f"{s['mean']:.{d}f} ± {s['std']:.{d}f}"


def eval_table(path):
    r = json.load(open(path))
    sc = r["scenario"]
    print(f"preset `{sc['preset']}`, world {sc['world_seed']}, paths {sc['paths']}, "
          f"{sc['episodes']} episodes each, threshold {sc['sinr_threshold_db']} dB\n")
    print("| policy | handovers | outage % | ping-pongs | cost (mean ± ci95) | HO vs greedy |")
    print("|---|---:|---:|---:|---:|---:|")
    for x in r["results"]:
        red = x.get("ho_reduction_vs_greedy_pct")
        name = x["policy"] + ("" if x["deployable"] else " (bound)")
        print(f"| {name} | {f(x['handovers'])} | {f(x['outage_pct'], 3)} | {x['ping_pongs']['mean']:.2f} | "
              f"{x['cost']['mean']:.1f} ± {x['cost']['ci95']:.1f} | {'-' if red is None else ('0.0 %' if abs(red) < 0.05 else f'{-red:+.1f} %')} |")
    best = {}
    for x in r.get("frontier", []):
        if x["policy"] not in best or x["cost"]["mean"] < best[x["policy"]]["cost"]["mean"]:
            best[x["policy"]] = x
    for k, x in best.items():
        print(f"| best tuned {k} ({x['param']} = {x['value']:g}) | {f(x['handovers'])} | {f(x['outage_pct'], 3)} | - | "
              f"{x['cost']['mean']:.1f} ± {x['cost']['ci95']:.1f} | - |")


def train_table(d):
    for algo in ("dqn", "ddqn"):
        try:
            t = json.load(open(f"{d}/{algo}-train.json"))
        except FileNotFoundError:
            continue
        w = t["wall_s"]
        print(f"\n{algo}: {w['total']:.0f} s wall ({w['individual']:.0f} s individual, {w['fine_tune']:.0f} s "
              f"fine-tune), {t['threads']} threads, commit {t['git_commit']}, sync_every {t.get('sync_every')}\n")
        print(f"`{t['command']}`\n")
        print("| path | cosine before | cosine after | euclidean before | euclidean after |")
        print("|---:|---:|---:|---:|---:|")
        for s in t["similarity"]:
            ca = "-" if s["cosine_after"] is None else f"{s['cosine_after']:.4f}"
            ea = "-" if s["euclidean_after"] is None else f"{s['euclidean_after']:.2f}"
            print(f"| {s['path']} | {s['cosine_before']:.4f} | {ca} | {s['euclidean_before']:.2f} | {ea} |")


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("eval", "train"):
        print(__doc__)
        sys.exit(2)
    (eval_table if sys.argv[1] == "eval" else train_table)(sys.argv[2])
