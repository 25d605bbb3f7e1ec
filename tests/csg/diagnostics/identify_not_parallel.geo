# Only parallel planes: Netgen's map for them is a translation.
# CHECK: 7:10: error: identify periodic: the planes 'a' and 'b' are not parallel (only a translation is supported)
algebraic3d
solid a = plane (0, 0, 0; -1, 0, 0);
solid b = plane (0, 0, 0; 0, -1, 0);
solid c = a and b and orthobrick (-1, -1, 0; 1, 1, 1);
identify periodic a b;
tlo c;
