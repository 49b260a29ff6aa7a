"""Shared by the results tables (stage2_pairs/pairs_table.py, side_by_side_39/table.py): a run's
`policy.bin` row of eval50/results.md, issue 12's target, and a first stage's danger over its
last 8 evaluations on the validation seeds (selection.csv, RESULTS 37's measure)."""
import csv, os

def row_of(results_md):
    """(success, danger-state rate) of the mact row, None when the file is missing."""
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

def first_stage(run_dir):
    """(last validation success, its danger, mean danger of the last 8 validations) of stage 1."""
    sel = list(csv.DictReader(open(os.path.join(run_dir, '0_stage1', 'selection.csv'))))
    d8 = sum(float(r['danger_rate']) for r in sel[-8:]) / len(sel[-8:])
    return float(sel[-1]['success_rate']), float(sel[-1]['danger_rate']), d8
