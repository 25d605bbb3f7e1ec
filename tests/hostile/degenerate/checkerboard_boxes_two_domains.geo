algebraic3d
# four boxes in a checkerboard around the edge x = 1, z = 1: two domains, each two boxes touching along the edge
solid a = orthobrick(0, 0, 0; 1, 1, 1) or orthobrick(1, 0, 1; 2, 1, 2);
solid b = orthobrick(1, 0, 0; 2, 1, 1) or orthobrick(0, 0, 1; 1, 1, 2);
tlo a;
tlo b;
