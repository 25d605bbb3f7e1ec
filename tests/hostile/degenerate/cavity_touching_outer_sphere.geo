algebraic3d
# a ball with a spherical cavity touching the outer sphere at (1, 0, 0): colinear normals (section 3.3)
solid s = sphere(0, 0, 0; 1) and not sphere(0.5, 0, 0; 0.5);
tlo s;
