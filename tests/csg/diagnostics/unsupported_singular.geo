# CHECK: 4:1: error: `singular` is not supported yet
algebraic3d
solid a = orthobrick (0, 0, 0; 1, 1, 1);
singular edge 0.5 a a;
tlo a;
