algebraic3d
# two wedges of 22.6 degrees opening to -x and +x, touching along the line x = z = 0 (a bow tie)
solid a = orthobrick(-1, 0, -1; 1, 1, 1) and plane(0, 0, 0; 0.2, 0, 1) and plane(0, 0, 0; 0.2, 0, -1);
solid b = orthobrick(-1, 0, -1; 1, 1, 1) and plane(0, 0, 0; -0.2, 0, 1) and plane(0, 0, 0; -0.2, 0, -1);
solid s = a or b;
tlo s;
