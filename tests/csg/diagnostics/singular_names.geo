# CHECK: 5:1: error: singular point: wrong form; expected singular point [factor] SOLID1 SOLID2 SOLID3 [-factor=Q] [-levels=N] [-maxh=H] [-tlo=N];
algebraic3d
solid a = orthobrick (0, 0, 0; 1, 1, 1);
solid b = plane (0, 0, 0; 0, 0, -1);
singular point 0.5 a b;
tlo a;
