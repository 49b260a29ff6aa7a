#!/usr/bin/env python3
"""Which candidate of a selection.csv the shipped rule chooses (learner/policy_selector.h:
score = success - 10 x danger; below 50% success, success alone ranks; the latest candidate
within 0.05 of the top is chosen), and which the maximum-score rule of the first binary of
docs/RESULTS.md section 23 chose.  Usage: rechoose.py RUN/1_stage2/selection.csv ..."""
import csv
import sys


def choose(path, weight=10.0, min_success=0.5, tolerance=0.05, maximum=False):
    top = chosen = None
    for row in csv.DictReader(open(path)):
        success, danger = float(row["success_rate"]), float(row["danger_rate"])
        eligible = success >= min_success
        key = success - weight * danger if eligible else success
        c = (eligible, key, int(row["env_steps"]), success, danger)
        if top is None or (eligible and not top[0]) or (eligible == top[0] and key > top[1]):
            top = chosen = c
        elif not maximum and eligible == top[0] and key >= top[1] - tolerance:
            chosen = c
    return chosen


for path in sys.argv[1:]:
    rule, first = choose(path), choose(path, maximum=True)
    last = list(csv.DictReader(open(path)))[-1]["env_steps"]
    print(f"{path}: shipped rule {rule[2]} ({100 * rule[3]:.0f}% / {100 * rule[4]:.2f}%), "
          f"maximum {first[2]} ({100 * first[3]:.0f}% / {100 * first[4]:.2f}%), last {last}")
