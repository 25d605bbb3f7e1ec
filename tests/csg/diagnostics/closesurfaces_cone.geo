# identify closesurfaces between a cone and a cylinder: cones are not supported.
# CHECK: 7:24: error: identify closesurfaces: 'a' is neither a plane, a sphere nor a cylinder (supported: two parallel planes, two coaxial cylinders, two concentric spheres)
algebraic3d
solid a = cone (0, 0, 0; 1; 0, 0, 1; 0.5);
solid b = cylinder (0, 0, 0; 0, 0, 1; 2);
solid c = b and not a and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 1; 0, 0, 1);
identify closesurfaces a b;
tlo c;
