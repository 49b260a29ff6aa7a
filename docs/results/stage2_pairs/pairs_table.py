#!/usr/bin/env python3
"""pairs_table.py LIST [OUTROOT]: RESULTS 38's table. For each start in LIST ("TAG SRC_RUN_DIR
SEED"): the first stage's last validation (success / danger) and its mean danger over the last 8
evaluations, the cluster's own second stage (SRC/eval50) and one process's from the same start
(OUTROOT/TAG/eval50; pairs.sh), on 50 evaluation episodes. Inside = >= 95% success and <= 1%
danger-state rate (issue 12's target)."""
import csv, os, sys

def row_of(results_md):
    if not os.path.exists(results_md):
        return None
    for line in open(results_md):
        if '| mact |' in line:
            cells = [c.strip() for c in line.split('|')]
            return float(cells[5]), float(cells[6])
    return None

def inside(r):
    return r is not None and r[0] >= 0.95 and r[1] <= 0.01

def fmt(r):
    if r is None:
        return '-'
    s = f'{r[0] * 100:.0f}% / {r[1] * 100:.2f}%'
    return f'**{s}**' if inside(r) else s

lst = sys.argv[1]
out = sys.argv[2] if len(sys.argv) > 2 else '/work/runs/s26/pairs'
rows = []
for line in open(lst):
    if not line.strip():
        continue
    tag, src, seed = line.split()
    sel = list(csv.DictReader(open(os.path.join(src, '0_stage1', 'selection.csv'))))
    last = sel[-1]
    danger8 = sum(float(r['danger_rate']) for r in sel[-8:]) / len(sel[-8:])
    cluster = row_of(os.path.join(src, 'eval50', 'results.md'))
    one = row_of(os.path.join(out, tag, 'eval50', 'results.md'))
    rows.append((tag, seed, float(last['success_rate']), float(last['danger_rate']), danger8, cluster, one))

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
