# CHECK: 3:9: error: curve2d 'prof': segment 2: point number 4 is not one of 1..3
algebraic3d
curve2d prof = (3; 1, 0; 1, 1; 0, 1; 2; 2, 1, 2; 2, 2, 4);
solid a = sphere (0, 0, 0; 1);
tlo a;
