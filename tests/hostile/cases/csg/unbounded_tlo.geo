algebraic3d
solid s = plane (0, 0, 0; 0, 0, 1);
tlo s;
