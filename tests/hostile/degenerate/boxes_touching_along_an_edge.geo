algebraic3d
# two boxes sharing only the edge x = 1, z = 1 (a non-manifold union)
solid s = orthobrick(0, 0, 0; 1, 1, 1) or orthobrick(1, 0, 1; 2, 1, 2);
tlo s;
