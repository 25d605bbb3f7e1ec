# CHECK: 5:1: error: `identify` is not supported yet
algebraic3d
solid a = orthobrick (0, 0, 0; 1, 1, 1);
tlo a;
identify periodic p1 p2;
