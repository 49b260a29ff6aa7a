#!/usr/bin/env python3
"""table.py [DIR]: RESULTS 39's side-by-side table from the runs collected in DIR (this folder):
per seed, the README's cluster (readme_sSEED, here or, for seeds 41-45, RESULTS 38's in ../free38/)
and one process (one_sSEED): the first stage's validation at 300k, its danger over the last 8
validations (RESULTS 37's measure), and policy.bin on 50 evaluation episodes (bold: inside >= 95%
success, <= 1% danger-state rate)."""
import glob, os, re, sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
from eval_rows import first_stage, fmt, inside, row_of  # noqa: E402

here = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))

def run(path):
    if not os.path.isdir(path):
        return None
    success, danger, d8 = first_stage(path)
    result = row_of(os.path.join(path, 'eval50', 'results.md'))
    return dict(start='%.0f%% / %.2f%%; %.1f%%' % (100 * success, 100 * danger, 100 * d8), result=result)

seeds = sorted({int(re.search(r'_s(\d+)$', p).group(1)) for p in glob.glob(os.path.join(here, '*_s*'))
                if os.path.isdir(p)})
print('| seed | cluster: first stage at 300k (validation; danger, last 8) | cluster: `policy.bin` | '
      'one process: first stage at 300k | one process: `policy.bin` |')
print('|---|---|---|---|---|')
n = {'c': [0, 0], 'o': [0, 0]}
for s in seeds:
    c = run(os.path.join(here, 'readme_s%d' % s)) or run(os.path.join(here, '..', 'free38', 'readme_s%d' % s))
    o = run(os.path.join(here, 'one_s%d' % s))
    cells = []
    for key, r in (('c', c), ('o', o)):
        if r is None:
            cells += ['-', '-']
            continue
        n[key][0] += inside(r['result'])
        n[key][1] += 1
        cells += [r['start'], fmt(r['result'])]
    print('| %d | %s |' % (s, ' | '.join(cells)))
print()
print('inside: the cluster %d of %d, one process %d of %d' % (n['c'][0], n['c'][1], n['o'][0], n['o'][1]))
