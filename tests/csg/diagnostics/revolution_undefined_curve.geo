# CHECK: 4:41: error: undefined curve2d 'prfo'; did you mean 'prof'?
algebraic3d
curve2d prof = (3; 1, 0; 1, 1; 0, 0; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);
solid a = revolution (0, 0, 0; 1, 0, 0; prfo);
tlo a;
