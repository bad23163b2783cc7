#!/usr/bin/env python3
"""Does the six-objective front contain the paper's two-objective extremes? (docs/STUDY.md)

    suspopt reproduce --out out/paper
    suspopt optimize --objectives SA,PA,RA,TF,TV,SD --out out/six [--pop 400 --generations 400]
    python3 scripts/six_objective_projection.py out/paper out/six

For each of the paper's five pairs, X (best comfort metric) and Y (best safety metric) of
``reproduce`` against the six-objective front: the front's best value of the point's own
objective, and how many of its designs are within 1 % of the point in both objectives of
the pair. Plain Python, no packages.
"""

import csv
import sys
from pathlib import Path


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main(paper, six):
    points = rows(Path(paper) / "points.csv")
    front = [{k: float(v) for k, v in r.items()} for r in rows(Path(six) / "fronts" / "SA-PA-RA-TF-TV-SD.csv")]
    print(f"{six}: {len(front)} designs on the six-objective front")
    matched = 0
    for k, (a, b) in enumerate([("SA", "TF"), ("SA", "TV"), ("SA", "SD"), ("PA", "TF"), ("RA", "TF")], 1):
        for label, own in ((f"X{k}", a), (f"Y{k}", b)):
            p = next(r for r in points if r["point"] == label)
            pa, pb, ref = float(p[a]), float(p[b]), float(p[own])
            best = min(r[own] for r in front)
            near = sum(1 for r in front if r[a] <= 1.01 * pa and r[b] <= 1.01 * pb)
            matched += near > 0
            print(f"  {a}-{b} {label}: {own} {ref:.5g}; six-objective best {best:.5g} ({100 * (best / ref - 1):+.2f} %); within 1 % in both: {near}")
    print(f"  {matched} of 10 points matched")


if __name__ == "__main__":
    main(*sys.argv[1:3])
