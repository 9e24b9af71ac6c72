# An independent count of the excerpt's KPIs (plain Python, no mslsim code), the expectations of
# tests/matches/test_refbox_kpis.cpp: python3 count_excerpt.py [ZIP]
import json, math, re, sys, zipfile
z=zipfile.ZipFile(sys.argv[1] if len(sys.argv)>1 else '2016-07-03_TechUnited-Water_excerpt.zip')
name=lambda suffix: [n for n in z.namelist() if n.endswith(suffix) and not n.endswith('.A.msl') and not n.endswith('.B.msl') or (suffix!='.msl' and n.endswith(suffix))][0]
ev=[l.strip().split(',') for l in z.read(name('.msl')).decode().splitlines() if re.match(r'^\d{13},',l)]
def desc(f): return f[4].replace('CYAN ','').replace('MAGENTA ','')
halves=[]; openh=None
for f in ev:
    d=desc(f); t=int(f[0])/1000
    if openh is not None and d in ('Halftime','End Game','1st half','2nd half','Overtime 1st half','Overtime 2nd half'):
        halves.append((openh,t)); openh=None
    if d in ('1st half','2nd half','Overtime 1st half','Overtime 2nd half'): openh=t
H=sum(b-a for a,b in halves); print('halves',len(halves),'s',round(H,3))
inh=lambda t: any(a-1e-9<=t<=b+1e-9 for a,b in halves)
cnt={}
for f in ev:
    t=int(f[0])/1000
    if inh(t): cnt[desc(f)]=cnt.get(desc(f),0)+1
print(cnt)
# in play: START to next event
play=0; st=None
for f in ev:
    t=int(f[0])/1000; d=desc(f)
    if st is not None and d!='START':
        a,b=st,t
        for h0,h1 in halves: play+=max(0,min(b,h1)-max(a,h0))
        st=None
    if d=='START' and st is None: st=t
print('in play s',round(play,3),'share',round(play/H,4))
for fn in [name('.A.msl'),name('.B.msl')]:
    d=sorted(json.loads(z.read(fn)),key=lambda e:e['timestamp'])
    paths={}; sp=[]; pairs=0
    for e in d:
        t=e['timestamp']/1000
        for r in e['worldstate']['robots']:
            p=r['pose']; last=paths.get(r['id'])
            if last:
                dt=t-last[0]; dd=math.hypot(p[0]-last[1],p[1]-last[2])
                if dt>0 and dt<=1.0 and dd/dt<=7.0:
                    last[3]+=dd; pairs+=1
                    if dd/dt>=0.2: sp.append(dd/dt)
                if dt>0: paths[r['id']]=[t,p[0],p[1],last[3]]
            else: paths[r['id']]=[t,p[0],p[1],0.0]
    print(fn, {k:round(v[3],3) for k,v in paths.items()}, 'moving pairs',len(sp),'of',pairs)
# the match window: the first kick-off at or before the first half's command to the last half's end
first_half=halves[0][0]; ko=[int(f[0])/1000 for f in ev if desc(f)=='Kickoff' and int(f[0])/1000<=first_half]
w0=ko[0] if ko else first_half; w1=halves[-1][1]
win=[f for f in ev if w0-1e-9<=int(f[0])/1000<=w1+1e-9]
c2={}
for f in win: c2[desc(f)]=c2.get(desc(f),0)+1
print('window',w0,w1,c2)
print('STARTs in file',sum(1 for f in ev if desc(f)=='START'))
