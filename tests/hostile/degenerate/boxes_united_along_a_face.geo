algebraic3d
# the union of two boxes touching along a face: one box 2 x 1 x 1
solid s = orthobrick(0, 0, 0; 1, 1, 1) or orthobrick(1, 0, 0; 2, 1, 1);
tlo s;
