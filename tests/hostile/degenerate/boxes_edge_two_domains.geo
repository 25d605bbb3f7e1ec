algebraic3d
# two boxes sharing only an edge, one domain each
solid a = orthobrick(0, 0, 0; 1, 1, 1);
solid b = orthobrick(1, 0, 1; 2, 1, 2);
tlo a;
tlo b;
