# identify closesurfaces between two parallel cylinders off each other's axis: not supported.
# CHECK: 7:10: error: identify closesurfaces: the cylinders 'a' and 'b' are not coaxial (only cylinders on one axis are supported)
algebraic3d
solid a = cylinder (0.01, 0, 0; 0.01, 0, 1; 1);
solid b = cylinder (0, 0, 0; 0, 0, 1; 1.1);
solid c = b and not a and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 1; 0, 0, 1);
identify closesurfaces a b;
tlo c;
