import glob,os,csv,statistics as st
# Run from anywhere: python3 docs/results/stage2_draws/this file (reads the runs under docs/results/).
R=os.path.join(os.path.dirname(os.path.abspath(__file__)), '..') + '/'
groups=[('cluster clocked',glob.glob(R+'lockstep/ls_s*[0-9]')+glob.glob(R+'lockstep/readme_s*')+glob.glob(R+'clock/readme_s*')+[R+'clock/ed69704_s30']),('one actor',glob.glob(R+'clock/one_s*')),('free-running',glob.glob(R+'warmup_fixed/*_s*')+glob.glob(R+'side_by_side/c_s*')),('inproc',glob.glob(R+'side_by_side/inproc_s*')+glob.glob(R+'clock/inproc_s*')+[R+'lockstep/inproc_s37'])]
for name,ds in groups:
    out=[]
    for d in sorted(ds):
        try:
            r1=list(csv.DictReader(open(d+'/0_stage1/selection.csv')))
            r2=list(csv.DictReader(open(d+'/1_stage2/selection.csv')))
        except Exception: continue
        dg=st.mean(float(r['danger_rate']) for r in r1[-8:])*100
        sc=st.mean(float(r['success_rate']) for r in r1[-8:])*100
        a2=st.mean(float(r['success_rate']) for r in r2[1:])
        out.append((dg,sc,a2,os.path.basename(d)))
    print(name, 'mean last-8 danger %.2f success %.1f' % (st.mean(o[0] for o in out), st.mean(o[1] for o in out)))
    print('   ', ' '.join(f'{o[3]}:{o[0]:.1f}/{o[1]:.0f}->{o[2]:.2f}' for o in sorted(out)))
