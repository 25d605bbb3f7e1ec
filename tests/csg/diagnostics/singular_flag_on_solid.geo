# CHECK: 3:7: error: -factor, -levels and -tlo are flags of a singular statement, not of solid 'a'
algebraic3d
solid a = orthobrick (0, 0, 0; 1, 1, 1) -factor=0.5;
tlo a;
