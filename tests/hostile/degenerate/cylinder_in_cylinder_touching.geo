algebraic3d
# a cylinder inside another touching it along a line (colinear normals along x = 1, z = 0)
solid outer = cylinder(0, 0, 0; 0, 1, 0; 1) and plane(0, 0, 0; 0, -1, 0) and plane(0, 1, 0; 0, 1, 0);
solid s = outer and not cylinder(0.5, 0, 0; 0.5, 1, 0; 0.5);
tlo s;
