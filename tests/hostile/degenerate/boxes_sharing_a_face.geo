algebraic3d
# two boxes touching along the face x = 1, one domain each
solid a = orthobrick(0, 0, 0; 1, 1, 1);
solid b = orthobrick(1, 0, 0; 2, 1, 1);
tlo a;
tlo b;
