algebraic3d
# a cone of half angle 30 degrees (tip at z = 1, on its top plane) inside a box reaching to z = 1.5, two domains: the tip is an inner point of the box domain's boundary
solid c = cone(0, 0, 0; 0.57735; 0, 0, 1; 0) and plane(0, 0, 0; 0, 0, -1) and plane(0, 0, 1; 0, 0, 1);
solid b = orthobrick(-1, -1, -0.5; 1, 1, 1.5) and not c;
tlo c;
tlo b;
