# CHECK: 3:11: error: wrong number of arguments for brick: expected (p1; p2; p3; p4), 3 numbers each, got 3; 3; 3
algebraic3d
solid a = brick (0, 0, 0; 1, 0, 0; 0, 1, 0);
tlo a;
