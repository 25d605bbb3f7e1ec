# CHECK: 6:10: error: identify periodic takes no flags
algebraic3d
solid a = plane (0, 0, 0; -1, 0, 0);
solid b = plane (1, 0, 0; 1, 0, 0);
solid c = a and b and orthobrick (-1, 0, 0; 2, 1, 1);
identify periodic a b -maxh=0.1;
tlo c;
