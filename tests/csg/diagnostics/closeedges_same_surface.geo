# CHECK: 7:10: error: identify closeedges: 'top', 'a' and 'top' must be three different surfaces
algebraic3d
solid a = plane (0, 0, 0; -1, 0, 0);
solid top = plane (0, 0, 1; 0, 0, 1);
solid c = a and top and orthobrick (-1, 0, 0; 2, 1, 2);
tlo c;
identify closeedges top a top;
