# identify closesurfaces between two tori of different core circles: not supported.
# CHECK: 7:10: error: identify closesurfaces: the tori 'a' and 'b' do not share their core circle (only tori of one centre, axis and major radius are supported)
algebraic3d
solid a = torus (0, 0, 0; 0, 0, 1; 2; 0.5);
solid b = torus (0, 0, 0; 0, 0, 1; 2.1; 0.55);
solid c = b and not a;
identify closesurfaces a b;
tlo c;
