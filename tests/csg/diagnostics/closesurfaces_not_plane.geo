# CHECK: 6:26: error: identify closesurfaces: 'b' must be a plane (only two parallel planes are supported yet)
algebraic3d
solid a = plane (0, 0, 0; 0, 0, -1);
solid b = sphere (0, 0, 0; 2);
solid c = a and b;
identify closesurfaces a b;
tlo c;
