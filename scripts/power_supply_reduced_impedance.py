#!/usr/bin/env python3
# Independent check of the reduced C-R-F impedance of one track of cases/library/power_2x25kv_at.yaml
# (simplified Carson, bonding C+M and rails+PW, Kron reduction), numpy only; tests/power_supply compares
# the C++ reduction with these numbers. Usage: /usr/bin/python3 scripts/power_supply_reduced_impedance.py
import numpy as np
f=50; rho=100; w=2*np.pi*f; De=658.87*np.sqrt(rho/f); Re=np.pi**2*1e-4*f
def conds(rm):
    # name group y z d r gmr
    return [('C',0,0,5.0,0.01549,0.1451,0),('M',0,0,6.5,0.0175,rm,0),('F',2,-3.9175,8.7,0.0234,0.056,0),
            ('PW',1,-3.2675,6.0,0.0163,0.2143,0),('R1',1,0.7175,0,0.146,0.024,0.056852),('R2',1,-0.7175,0,0.146,0.024,0.056852)]
def zred(rm):
    c=conds(rm); n=len(c); Z=np.zeros((n,n),complex)
    for i in range(n):
        for j in range(n):
            if i==j:
                g=c[i][6] or 0.7788*c[i][4]/2
                Z[i,j]=c[i][5]+Re+1j*w*2e-4*(np.log(1/g)+np.log(De))
            else:
                d=np.hypot(c[i][2]-c[j][2],c[i][3]-c[j][3]); Z[i,j]=Re+1j*w*2e-4*(np.log(1/d)+np.log(De))
    first={}; rest=[]
    for i,k in enumerate(c):
        if k[1] not in first: first[k[1]]=i
        else: rest.append(i)
    order=[first[0],first[1],first[2]]+rest
    T=np.zeros((n,n))
    for j,o in enumerate(order): T[o,j]=1
    for j in range(3,n): T[first[c[order[j]][1]],j]=-1
    Zt=T.T@Z@T
    Zaa=Zt[:3,:3]; Zab=Zt[:3,3:]; Zbb=Zt[3:,3:]
    return Zaa-Zab@np.linalg.solve(Zbb,Zab.T)
for rm in (0.794,0.2):
    z=zred(rm)
    print(rm, 'Z_CC',np.round(z[0,0],4),'Z_RR',np.round(z[1,1],4),'Z_FF',np.round(z[2,2],4),'Z_CR',np.round(z[0,1],4),'Z_CF',np.round(z[0,2],4),'Z_RF',np.round(z[1,2],4),
      'loop C-R', np.round(z[0,0]+z[1,1]-2*z[0,1],4), 'loop C-F', np.round(z[0,0]+z[2,2]-2*z[0,2],4))
