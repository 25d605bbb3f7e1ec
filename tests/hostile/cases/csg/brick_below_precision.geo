algebraic3d
solid s = orthobrick(0, 0, 0; 1, 1, 1e-13);
tlo s;
