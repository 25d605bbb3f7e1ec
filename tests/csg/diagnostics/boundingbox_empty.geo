# CHECK: 3:1: error: boundingbox: needs x1 < x2, y1 < y2 and z1 < z2
algebraic3d
boundingbox (1, -1, -1; -1, 1, 1);
solid a = sphere (0, 0, 0; 1);
tlo a;
