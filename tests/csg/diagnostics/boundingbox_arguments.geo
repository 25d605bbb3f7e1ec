# CHECK: 3:1: error: boundingbox needs (x1, y1, z1; x2, y2, z2)
algebraic3d
boundingbox (-1, -1, -1; 1, 1);
solid a = sphere (0, 0, 0; 1);
tlo a;
