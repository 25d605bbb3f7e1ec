# CHECK: 5:21: error: undefined solid 'bb'; did you mean 'b'?
algebraic3d
solid a = plane (0, 0, 0; -1, 0, 0);
solid b = plane (1, 0, 0; 1, 0, 0);
identify periodic a bb;
solid c = a and b and orthobrick (-1, 0, 0; 2, 1, 1);
tlo c;
