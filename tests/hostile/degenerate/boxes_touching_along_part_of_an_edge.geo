algebraic3d
# two boxes sharing the segment y in [0.5, 1] of the edge x = 1, z = 1
solid s = orthobrick(0, 0, 0; 1, 1, 1) or orthobrick(1, 0.5, 1; 2, 2, 2);
tlo s;
