# CHECK: 5:1: error: singular: the factor must lie between 0 and 1 (the size ratio of neighbouring layers)
algebraic3d
solid a = orthobrick (0, 0, 0; 1, 1, 1);
solid b = plane (0, 0, 0; 0, 0, -1);
singular edge a b -factor=2;
tlo a;
