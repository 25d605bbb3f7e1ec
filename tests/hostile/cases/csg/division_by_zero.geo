algebraic3d
solid s = sphere (0, 0, 0; 1 / 0);
tlo s;
