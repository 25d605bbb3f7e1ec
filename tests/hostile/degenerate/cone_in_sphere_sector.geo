algebraic3d
# a spherical sector: the cone of half angle 30 degrees with its tip at the centre (0, 0, 1) of a ball of radius 0.8, below the tip (z <= 1 touches the tip)
solid s = cone(0, 0, 0; 0.57735; 0, 0, 1; 0) and sphere(0, 0, 1; 0.8) and plane(0, 0, 1; 0, 0, 1);
tlo s;
