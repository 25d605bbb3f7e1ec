algebraic3d
# the double cone of half angle 5 degrees (tip at z = 1) cut by z >= 0 and z <= 2: two cones touching at their tips
solid s = cone(0, 0, 0; 0.0875; 0, 0, 1; 0) and plane(0, 0, 0; 0, 0, -1) and plane(0, 0, 2; 0, 0, 1);
tlo s;
