# CHECK: 7:25: error: identify closeedges: solid 'c' must be a single surface (it has 8)
algebraic3d
solid a = plane (0, 0, 0; -1, 0, 0);
solid b = plane (1, 0, 0; 1, 0, 0);
solid c = a and b and orthobrick (-1, 0, 0; 2, 1, 1);
tlo c;
identify closeedges a b c;
