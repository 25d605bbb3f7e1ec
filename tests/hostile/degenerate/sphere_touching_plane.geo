algebraic3d
# the plane z = 1 touches the sphere at its top (0, 0, 1): the solid is the whole ball
solid s = sphere(0, 0, 0; 1) and plane(0, 0, 1; 0, 0, 1);
tlo s;
