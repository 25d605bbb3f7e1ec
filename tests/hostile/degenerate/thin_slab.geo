algebraic3d
# a 10 x 10 plate 0.3 thick meshed at h 2: its side faces are strips far
# thinner than h (the close-edge sources of size3d refine them)
solid s = orthobrick(0, 0, 0; 10, 10, 0.3);
tlo s;
