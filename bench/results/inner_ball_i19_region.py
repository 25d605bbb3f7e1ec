import sys, numpy as np, re
def readvol(f):
    L=open(f).read().split("\n"); i=0; pts=[]; tets=[]; tris=[]
    while i<len(L):
        k=L[i].strip()
        if k=="surfaceelements":
            n=int(L[i+1]); tris=[list(map(int,L[i+2+j].split()))[5:8] for j in range(n)]; i+=n+2; continue
        if k=="volumeelements":
            n=int(L[i+1]); tets=[list(map(int,L[i+2+j].split()))[2:6] for j in range(n)]; i+=n+2; continue
        if k=="points":
            n=int(L[i+1]); pts=[list(map(float,L[i+2+j].split())) for j in range(n)]; i+=n+2; continue
        i+=1
    return np.array(pts), np.array(tets)-1, np.array(tris)-1
geo=open(sys.argv[2]).read()
sp=re.findall(r"sphere \(([-0-9.]+), ([-0-9.]+), ([-0-9.]+); ([0-9.]+)\)",geo)
ro=float(sp[0][3]); c=np.array(list(map(float,sp[1][:3]))); ri=float(sp[1][3])
u=c/np.linalg.norm(c); g=u*ro  # gap point on outer sphere
d=ro-ri-np.linalg.norm(c)
P,T,S=readvol(sys.argv[1])
cen=P[T].mean(axis=1); r=np.linalg.norm(cen-g,axis=1)
bins=[0,0.5,1,1.5,2,3,100]
h=np.histogram(r,bins)[0]
print(sys.argv[1],"gap %.4f"%d,"tets",len(T)," by dist from gap point",list(zip(bins[1:],h.tolist())))
