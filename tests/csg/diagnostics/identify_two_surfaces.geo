# identify names solids of one surface each (solid p = plane (...);).
# CHECK: 6:19: error: identify periodic: solid 'c' must be a single surface (it has 6)
algebraic3d
solid a = plane (0, 0, 0; -1, 0, 0);
solid c = orthobrick (0, 0, 0; 1, 1, 1);
identify periodic c a;
tlo c;
