algebraic3d
# the 30 degree cone's tip on the top face of a box around it (z = 1), two domains: the box's top face passes over the tip
solid c = cone(0, 0, 0; 0.57735; 0, 0, 1; 0) and plane(0, 0, 0; 0, 0, -1) and plane(0, 0, 1; 0, 0, 1);
solid b = orthobrick(-1, -1, -0.5; 1, 1, 1) and not c;
tlo c;
tlo b;
