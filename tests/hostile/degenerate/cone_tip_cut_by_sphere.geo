algebraic3d
# a cone of half angle 30 degrees (tip at z = 1) cut by a ball of radius 0.8 about the origin: the tip lies outside the ball (cut off by the sphere's cap)
solid s = cone(0, 0, 0; 0.57735; 0, 0, 1; 0) and sphere(0, 0, 0; 0.8);
tlo s;
