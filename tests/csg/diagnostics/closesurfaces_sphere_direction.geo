# identify closesurfaces between spheres: the prisms stand on the radial lines, -direction is refused.
# CHECK: 7:28: error: identify closesurfaces: -direction is not supported between curved surfaces (the prisms stand on S1's normal lines)
algebraic3d
solid a = sphere (0, 0, 0; 1);
solid b = sphere (0, 0, 0; 1.1);
solid c = b and not a;
identify closesurfaces a b -direction=[0,0,1];
tlo c;
