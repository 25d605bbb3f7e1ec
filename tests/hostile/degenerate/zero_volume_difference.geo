algebraic3d
# a box minus itself: an empty solid
solid b = orthobrick(0, 0, 0; 1, 1, 1);
solid s = b and not b;
tlo s;
