algebraic3d
solid s = sphere (0, 0, 0; 1e300 * 1e300);
tlo s;
