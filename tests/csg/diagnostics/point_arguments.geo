# CHECK: 4:1: error: point needs (x, y, z)
algebraic3d
solid c = orthobrick (0, 0, 0; 1, 1, 1);
point (0.5, 0.5);
tlo c;
