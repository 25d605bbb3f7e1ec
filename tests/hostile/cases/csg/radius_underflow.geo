algebraic3d
solid s = sphere(0, 0, 0; 1e-300);
tlo s;
