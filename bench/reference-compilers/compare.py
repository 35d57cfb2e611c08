#!/usr/bin/env python3
"""Compares two shader-db CSVs (e.g. this build's against
../shared/calibration/stats.csv): per target, how many rows match on status,
on every statistic, and per column how many are identical. A faithful build
of the same compilers reproduces the reference exactly.

Usage: compare.py REFERENCE.csv MINE.csv [--show N]   (Markdown on stdout)
"""

import argparse
import csv
import sys

KEY = ("path", "variant", "target")
NOT_STATS = {"set", "path", "variant", "stage", "target", "status", "error", "shaderdb_stage"}


def load(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    return {tuple(r.get(k, "") for k in KEY): r for r in rows}, (rows[0].keys() if rows else [])


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("reference")
    parser.add_argument("mine")
    parser.add_argument("--show", type=int, default=3,
                        help="differing rows listed per target and column")
    args = parser.parse_args()

    reference, columns = load(args.reference)
    mine, _ = load(args.mine)
    stats = [c for c in columns if c not in NOT_STATS]
    targets = sorted({k[2] for k in reference})

    print("| target | rows (ref / both) | same status | all statistics identical |"
          " per column: identical / compared |")
    print("|---|---|---|---|---|")
    details = []
    for target in targets:
        keys = [k for k in reference if k[2] == target]
        both = [k for k in keys if k in mine]
        same_status = sum(reference[k]["status"] == mine[k]["status"] for k in both)
        ok = [k for k in both if reference[k]["status"] == "ok" == mine[k]["status"]]
        used = [c for c in stats if any(reference[k].get(c, "") != "" for k in ok)]
        identical = sum(all(reference[k].get(c, "") == mine[k].get(c, "") for c in used)
                        for k in ok)
        per_column = []
        for column in used:
            same = [k for k in ok if reference[k].get(column, "") == mine[k].get(column, "")]
            per_column.append(f"{column} {len(same)}/{len(ok)}")
            differing = [k for k in ok if k not in set(same)][: args.show]
            for k in differing:
                details.append(f"- {target} {column}: {k[0]} {k[1]} ref {reference[k].get(column)}"
                               f" mine {mine[k].get(column)}")
        print(f"| {target} | {len(keys)} / {len(both)} | {same_status} / {len(both)} |"
              f" {identical} / {len(ok)} | {', '.join(per_column)} |")
        for k in both:
            if reference[k]["status"] != mine[k]["status"]:
                details.append(f"- {target} status: {k[0]} {k[1]} ref {reference[k]['status']}"
                               f" mine {mine[k]['status']} ({mine[k].get('error', '')[:120]})")
    if details:
        print("\nDiffering rows (first of each kind):\n")
        print("\n".join(details))
    return 0


if __name__ == "__main__":
    sys.exit(main())
