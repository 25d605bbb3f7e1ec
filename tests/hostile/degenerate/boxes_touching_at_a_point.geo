algebraic3d
# two boxes sharing only the corner (1, 1, 1)
solid s = orthobrick(0, 0, 0; 1, 1, 1) or orthobrick(1, 1, 1; 2, 2, 2);
tlo s;
