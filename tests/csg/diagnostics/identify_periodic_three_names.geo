# CHECK: 7:10: error: identify periodic needs two solids: identify periodic S1 S2;
algebraic3d
solid a = plane (0, 0, 0; -1, 0, 0);
solid b = plane (1, 0, 0; 1, 0, 0);
solid c = a and b and orthobrick (-1, 0, 0; 2, 1, 1);
tlo c;
identify periodic a b c;
