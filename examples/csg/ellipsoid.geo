# ellipsoid with semi-axes 20, 10, 5 cut by the plane z = 2
algebraic3d
solid e = ellipsoid (0, 0, 0; 20, 0, 0; 0, 10, 0; 0, 0, 5)
      and plane (0, 0, 2; 0, 0, 1);
tlo e;
