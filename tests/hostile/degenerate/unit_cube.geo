algebraic3d
# the unit cube, for the extreme mesh sizes
solid s = orthobrick(0, 0, 0; 1, 1, 1);
tlo s;
