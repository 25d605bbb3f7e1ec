# identify closesurfaces between a cone and a cylinder: surfaces of two kinds are refused.
# CHECK: 7:26: error: identify closesurfaces: 'b' is a cylinder and 'a' a cone (supported: two parallel planes, two coaxial cylinders, two concentric spheres, two coaxial cones of one half-angle, two tori of one centre, axis and major radius, two ellipsoids)
algebraic3d
solid a = cone (0, 0, 0; 1; 0, 0, 1; 0.5);
solid b = cylinder (0, 0, 0; 0, 0, 1; 2);
solid c = b and not a and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 1; 0, 0, 1);
identify closesurfaces a b;
tlo c;
