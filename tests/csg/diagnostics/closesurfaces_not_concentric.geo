# identify closesurfaces between two spheres with different centres: not supported.
# CHECK: 7:10: error: identify closesurfaces: the spheres 'a' and 'b' are not concentric (only concentric spheres are supported)
algebraic3d
solid a = sphere (0, 0, 0.01; 1);
solid b = sphere (0, 0, 0; 1.1);
solid c = b and not a;
identify closesurfaces a b;
tlo c;
