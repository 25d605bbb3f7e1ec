# CHECK: 4:1: error: second boundingbox (the first is at 3:1)
algebraic3d
boundingbox (-1, -1, -1; 1, 1, 1);
boundingbox (-2, -2, -2; 2, 2, 2);
solid a = sphere (0, 0, 0; 1);
tlo a;
