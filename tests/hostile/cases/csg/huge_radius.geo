algebraic3d
solid s = sphere (0, 0, 0; 1e999);
tlo s;
