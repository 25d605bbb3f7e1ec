algebraic3d
# two unit spheres touching at (1, 0, 0): one domain pinched to a point
solid s = sphere(0, 0, 0; 1) or sphere(2, 0, 0; 1);
tlo s;
