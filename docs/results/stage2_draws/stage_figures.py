# RESULTS 37's group figures over the runs under docs/results/ (run from anywhere):
# per group, the first stage's validation (mean over 150-300k, at its end), the mean danger and
# success over its last 8 evaluations, and the second stage's mean validation; then per run
# "name:danger/success->second stage's mean".
import glob, os, csv, statistics as st
R = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..') + '/'
groups = [('cluster clocked', glob.glob(R + 'lockstep/ls_s*[0-9]') + glob.glob(R + 'lockstep/readme_s*') +
           glob.glob(R + 'clock/readme_s*') + [R + 'clock/ed69704_s30']),
          ('one actor', glob.glob(R + 'clock/one_s*')),
          ('free-running', glob.glob(R + 'warmup_fixed/*_s*') + glob.glob(R + 'side_by_side/c_s*')),
          ('inproc', glob.glob(R + 'side_by_side/inproc_s*') + glob.glob(R + 'clock/inproc_s*') +
           [R + 'lockstep/inproc_s37'])]
for name, dirs in groups:
    runs = []
    for d in sorted(dirs):
        try:
            r1 = list(csv.DictReader(open(d + '/0_stage1/selection.csv')))
            r2 = list(csv.DictReader(open(d + '/1_stage2/selection.csv')))
        except OSError:
            continue
        runs.append({
            'name': os.path.basename(d),
            'mid': st.mean(float(r['success_rate']) for r in r1 if int(r['env_steps']) >= 150000),
            'end': float(r1[-1]['success_rate']),
            'danger8': st.mean(float(r['danger_rate']) for r in r1[-8:]) * 100,
            'success8': st.mean(float(r['success_rate']) for r in r1[-8:]) * 100,
            'stage2': st.mean(float(r['success_rate']) for r in r2[1:]),
        })
    mean = lambda k: st.mean(r[k] for r in runs)
    sd = lambda k: st.pstdev(r[k] for r in runs)
    print(f"{name:16s} n{len(runs):3d} stage1 val mean(150-300k) {mean('mid'):.3f} end {mean('end'):.3f} "
          f"sd {sd('end'):.3f}  last-8 danger {mean('danger8'):.2f} success {mean('success8'):.1f}  "
          f"stage2 val mean {mean('stage2'):.3f} sd {sd('stage2'):.3f}")
    print('   ', ' '.join(f"{r['name']}:{r['danger8']:.1f}/{r['success8']:.0f}->{r['stage2']:.2f}"
                          for r in sorted(runs, key=lambda r: (r['danger8'], r['success8'], r['stage2']))))
