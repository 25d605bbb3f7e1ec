algebraic3d
solid s = sphere(1e300, 0, 0; 1);
tlo s;
