algebraic3d
# a cone of half angle 19 degrees with a tilted axis (1, 2, 3) -> (1.5, 2.7, 3.2), tip at the end, on the end plane through it
solid c = cone(1, 2, 3; 0.3; 1.5, 2.7, 3.2; 0) and plane(1, 2, 3; -0.5, -0.7, -0.2) and plane(1.5, 2.7, 3.2; 0.5, 0.7, 0.2);
tlo c;
