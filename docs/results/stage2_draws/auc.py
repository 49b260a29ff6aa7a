import glob,os,csv,statistics as st
# Run from anywhere: python3 docs/results/stage2_draws/this file (reads the runs under docs/results/).
R=os.path.join(os.path.dirname(os.path.abspath(__file__)), '..') + '/'
groups=[('cluster clocked',glob.glob(R+'lockstep/ls_s*[0-9]')+glob.glob(R+'lockstep/readme_s*')+glob.glob(R+'clock/readme_s*')+[R+'clock/ed69704_s30']),('one actor',glob.glob(R+'clock/one_s*')),('free-running',glob.glob(R+'warmup_fixed/*_s*')+glob.glob(R+'side_by_side/c_s*')),('inproc',glob.glob(R+'side_by_side/inproc_s*')+glob.glob(R+'clock/inproc_s*')+[R+'lockstep/inproc_s37'])]
for name,ds in groups:
    a1=[];a2=[];e1=[]
    for d in ds:
        try:
            r1=list(csv.DictReader(open(d+'/0_stage1/selection.csv')))
            r2=list(csv.DictReader(open(d+'/1_stage2/selection.csv')))
        except Exception as e: continue
        a1.append(st.mean(float(r['success_rate']) for r in r1 if int(r['env_steps'])>=150000))
        e1.append(float(r1[-1]['success_rate']))
        a2.append(st.mean(float(r['success_rate']) for r in r2[1:]))
    print(f'{name:16s} n{len(a2):3d} stage1 val mean(150-300k) {st.mean(a1):.3f} end {st.mean(e1):.3f} sd {st.pstdev(e1):.3f}  stage2 val mean {st.mean(a2):.3f} sd {st.pstdev(a2):.3f}')
