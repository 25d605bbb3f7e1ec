algebraic3d
# a cone of half angle 30 degrees (radius 0.577 at z = 0, tip at z = 1) below its tip
solid s = cone(0, 0, 0; 0.57735; 0, 0, 1; 0) and plane(0, 0, 0; 0, 0, -1) and plane(0, 0, 1; 0, 0, 1);
tlo s;
