# One surface tlo per surface.
# CHECK: 8:9: error: surface tlo on the surface of 'mid2' again (first at 7:5): one surface tlo per surface
algebraic3d
solid box = orthobrick (0, 0, 0; 1, 1, 1);
solid mid = plane (0, 0, 0.5; 0, 0, 1);
solid mid2 = plane (0, 0, 0.5; 0, 0, -1);
tlo box mid;
tlo box mid2;
