algebraic3d
# a ball standing on a box, touching its top face at (0, 0, 0) only
solid s = orthobrick(-1, -1, -1; 1, 1, 0) or sphere(0, 0, 1; 1);
tlo s;
