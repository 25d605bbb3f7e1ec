algebraic3d
solid s = sphere(inf, 0, 0; 1);
tlo s;
