# identify closesurfaces pairs like surfaces only: a plane with a sphere is refused.
# CHECK: 7:26: error: identify closesurfaces: 'b' is a sphere and 'a' a plane (supported: two parallel planes, two coaxial cylinders, two concentric spheres, two coaxial cones of one half-angle, two tori of one centre, axis and major radius, two ellipsoids)
algebraic3d
solid a = plane (0, 0, 0; 0, 0, -1);
solid b = sphere (0, 0, 0; 2);
solid c = a and b;
identify closesurfaces a b;
tlo c;
