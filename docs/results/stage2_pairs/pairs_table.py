#!/usr/bin/env python3
"""pairs_table.py LIST [OUTROOT]: RESULTS 38's table. For each start in LIST ("TAG SRC_RUN_DIR
SEED"): the first stage's last validation (success / danger) and its mean danger over the last 8
evaluations, the cluster's own second stage (SRC/eval50) and one process's from the same start
(OUTROOT/TAG/eval50; pairs.sh), on 50 evaluation episodes. Inside = >= 95% success and <= 1%
danger-state rate (issue 12's target)."""
import os, sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
from eval_rows import first_stage, fmt, inside, row_of  # noqa: E402

lst = sys.argv[1]
out = sys.argv[2] if len(sys.argv) > 2 else '/work/runs/s26/pairs'
rows = []
for line in open(lst):
    if not line.strip():
        continue
    tag, src, seed = line.split()
    success, danger, danger8 = first_stage(src)
    cluster = row_of(os.path.join(src, 'eval50', 'results.md'))
    one = row_of(os.path.join(out, tag, 'eval50', 'results.md'))
    rows.append((tag, seed, success, danger, danger8, cluster, one))

print('| start (run) | seed | first stage at 300k, validation | danger, last 8 evaluations | the cluster\'s second stage | one process\'s second stage |')
print('|---|---|---|---|---|---|')
for tag, seed, s, d, d8, c, o in rows:
    print(f'| `{tag}` | {seed} | {s * 100:.0f}% / {d * 100:.2f}% | {d8 * 100:.1f}% | {fmt(c)} | {fmt(o)} |')
done = [r for r in rows if r[6] is not None]
print()
print(f'starts with both: {len(done)}; the cluster inside on {sum(inside(r[5]) for r in done)}, '
      f'one process inside on {sum(inside(r[6]) for r in done)}')
both = sum(inside(r[5]) and inside(r[6]) for r in done)
c_only = sum(inside(r[5]) and not inside(r[6]) for r in done)
o_only = sum(inside(r[6]) and not inside(r[5]) for r in done)
print(f'both inside {both}, the cluster only {c_only}, one process only {o_only}, neither {len(done) - both - c_only - o_only}')
