algebraic3d
# a 6 x 6 x 2 block with a step 0.25 high on half of its top, at h 2: the
# step's faces are strips thinner than h
solid a = orthobrick(0, 0, 0; 6, 6, 2);
solid b = orthobrick(0, 0, 0; 6, 3, 2.25);
solid s = a or b;
tlo s;
