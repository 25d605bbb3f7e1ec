# identify closesurfaces between two tori: not supported.
# CHECK: 7:24: error: identify closesurfaces: 'a' is neither a plane, a sphere nor a cylinder (supported: two parallel planes, two coaxial cylinders, two concentric spheres)
algebraic3d
solid a = torus (0, 0, 0; 0, 0, 1; 2; 0.5);
solid b = torus (0, 0, 0; 0, 0, 1; 2; 0.55);
solid c = b and not a;
identify closesurfaces a b;
tlo c;
