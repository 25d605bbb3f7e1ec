algebraic3d
# a box with a spherical cavity touching its bottom face at (0, 0, -1) from inside
solid s = orthobrick(-1, -1, -1; 1, 1, 1) and not sphere(0, 0, -0.5; 0.5);
tlo s;
