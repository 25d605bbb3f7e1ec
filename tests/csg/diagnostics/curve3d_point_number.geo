# CHECK: 3:9: error: curve3d 'path': segment 1: point number 3 is not one of 1..2
algebraic3d
curve3d path = (2; 0, 0, 0; 0, 0, 1; 1; 2, 1, 3);
solid a = sphere (0, 0, 0; 1);
tlo a;
