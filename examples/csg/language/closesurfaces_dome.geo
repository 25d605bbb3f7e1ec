# identify closesurfaces on half a spherical shell (radii 1 and 1.05, cut
# by the plane z = 0 through the centre), with -reflevels=1: two layers of
# prisms, the middle points on the radial lines at radius 1.025. The flat
# annulus at z = 0 holds the radial lines: a strip of quads, two per
# segment of the inner circle. Volume: 2/3 pi (1.05^3 - 1) = 0.33013.
algebraic3d
solid inner = sphere (0, 0, 0; 1);
solid outer = sphere (0, 0, 0; 1.05);
solid dome = outer and not inner and plane (0, 0, 0; 0, 0, -1);
identify closesurfaces inner outer -reflevels=1;
tlo dome;
