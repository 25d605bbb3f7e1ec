# CHECK: 3:1: error: `curve2d` is not supported yet
algebraic3d
curve2d prof = (3; 1, 0; 1, 1; 0, 1; 2; 2, 1, 2; 2, 2, 3);
solid a = sphere (0, 0, 0; 1);
tlo a;
