algebraic3d
# the top of a box bent down by 5 degrees at x = 1: faces meeting at 175 degrees
solid s = orthobrick(0, 0, 0; 2, 1, 1) and plane(1, 0, 1; 0.087155742747658, 0, 0.996194698091746);
tlo s;
