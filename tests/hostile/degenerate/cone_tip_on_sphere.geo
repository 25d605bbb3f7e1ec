algebraic3d
# a cone of half angle 30 degrees (tip at z = 1) cut by the unit sphere through its tip: the lower nappe near the tip lies inside the ball, the tip is on both surfaces
solid s = cone(0, 0, 0; 0.57735; 0, 0, 1; 0) and sphere(0, 0, 0; 1);
tlo s;
