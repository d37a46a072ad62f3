#!/usr/bin/env python3
# Generates the median selection networks of median_networks_inl.hpp:
#   python3 median_networks_gen.py paeth9 (3x3: Paeth's median-of-9 exchanges, 30 min/max)
#   python3 median_networks_gen.py 9 4    (3x3 from Batcher instead: 36 min/max)
#   python3 median_networks_gen.py 25 12  (5x5)
# Batcher's merge-exchange network (Knuth, TAOCP 3, 5.2.2 M) on the next power of two wires,
# the padding wires as -inf/+inf folded away (the split that gives the fewest ops), then dead
# min/max removed (only what reaches the median wire is kept).
import sys
def batcher(n):
    # Knuth's Algorithm M (Batcher merge exchange) for arbitrary n
    comps=[]
    t=1
    while (1<<t) < n: t+=1
    p=1<<(t-1)
    while p>0:
        q=1<<(t-1); r=0; d=p
        while True:
            for i in range(n-d):
                if (i & p)==r: comps.append((i,i+d))
            if q==p: break
            d=q-p; q>>=1; r=p
        p>>=1
    return comps
def gen(nin, rank, n=None):
    n = n or nin
    comps=batcher(n)
    # values: ('in',i) , ('-inf'), ('+inf'), ops list
    NEG,POS='NEG','POS'
    pad=n-nin
    lo=pad//2 if False else 0
    # choose sentinels: number of -inf = a, +inf = pad-a; rank shifts by a
    best=None
    for a in range(pad+1):
        wires=[('in',i) for i in range(nin)]+[NEG]*a+[POS]*(pad-a)
        ops=[]
        def mk(kind,x,y):
            if x==y: return x
            if kind=='min':
                if x==POS: return y
                if y==POS: return x
                if x==NEG or y==NEG: return NEG
            else:
                if x==NEG: return y
                if y==NEG: return x
                if x==POS or y==POS: return POS
            ops.append((kind,x,y)); return ('op',len(ops)-1)
        for i,j in comps:
            x,y=wires[i],wires[j]
            wires[i]=mk('min',x,y); wires[j]=mk('max',x,y)
        out=wires[rank+a]
        # DCE
        need=set(); stack=[out]
        while stack:
            v=stack.pop()
            if isinstance(v,tuple) and v[0]=='op' and v[1] not in need:
                need.add(v[1]); _,x,y=ops[v[1]]; stack+= [x,y]
        if best is None or len(need)<best[0]: best=(len(need),a,ops,need,out)
    return best
def emit(nin, rank, name):
    cnt,a,ops,need,out=gen(nin,rank, 1<<((nin-1).bit_length()))
    def nm(v):
        return 'p[%d]'%v[1] if v[0]=='in' else 't%d'%v[1]
    lines=[]
    for k in sorted(need):
        kind,x,y=ops[k]
        lines.append('  const V t%d = hn::%s(%s, %s);'%(k,'Min' if kind=='min' else 'Max',nm(x),nm(y)))
    lines.append('  return %s;'%nm(out))
    print('// %d min/max operations'%cnt, file=sys.stderr)
    return '\n'.join(lines)
PAETH9 = [(1,2),(4,5),(7,8),(0,1),(3,4),(6,7),(1,2),(4,5),(7,8),(0,3),(5,8),(4,7),(3,6),(1,4),
          (2,5),(4,7),(4,2),(6,4),(4,2)]
def emit_list(comps, nin, rank):
    # The same folding as gen(), for a given exchange list (min to the first wire).
    ops=[]
    wires=[('in',i) for i in range(nin)]
    for i,j in comps:
        x,y=wires[i],wires[j]
        ops.append(('min',x,y)); wires[i]=('op',len(ops)-1)
        ops.append(('max',x,y)); wires[j]=('op',len(ops)-1)
    out=wires[rank]
    need=set(); st=[out]
    while st:
        v=st.pop()
        if v[0]=='op' and v[1] not in need:
            need.add(v[1]); st+=[ops[v[1]][1],ops[v[1]][2]]
    nm=lambda v: 'p[%d]'%v[1] if v[0]=='in' else 't%d'%v[1]
    lines=['  const V t%d = hn::%s(%s, %s);'%(k,'Min' if ops[k][0]=='min' else 'Max',nm(ops[k][1]),nm(ops[k][2])) for k in sorted(need)]
    lines.append('  return %s;'%nm(out))
    print('// %d min/max operations'%len(need), file=sys.stderr)
    return '\n'.join(lines)
if __name__=="__main__":
    if sys.argv[1]=="paeth9": print(emit_list(PAETH9, 9, 4))
    else: print(emit(int(sys.argv[1]), int(sys.argv[2]), "x"))
