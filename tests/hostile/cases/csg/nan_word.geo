algebraic3d
solid s = sphere (nan, 0, 0; 1);
tlo s;
