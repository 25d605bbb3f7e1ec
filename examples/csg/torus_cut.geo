# half torus: cut by the plane y = 0 (two circles on the plane)
algebraic3d
solid t = torus (0, 0, 0; 0, 0, 1; 10; 3) and plane (0, 0, 0; 0, -1, 0);
tlo t;
