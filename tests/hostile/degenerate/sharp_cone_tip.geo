algebraic3d
# a cone of half angle 5 degrees (radius 0.0875 at z = 0, tip at z = 1), cut by z >= 0 and z <= 1 (the cut plane touches the tip)
solid s = cone(0, 0, 0; 0.0875; 0, 0, 1; 0) and plane(0, 0, 0; 0, 0, -1) and plane(0, 0, 1; 0, 0, 1);
tlo s;
