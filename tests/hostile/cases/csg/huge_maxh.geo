algebraic3d
solid s = sphere (0, 0, 0; 1) -maxh=1e999;
tlo s;
