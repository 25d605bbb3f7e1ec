# A surface tlo's surface is a solid of one surface.
# CHECK: 6:9: error: 'slab' has 2 surfaces: the surface of a surface tlo (tlo SOLID SURFACE) is a solid of one surface, e.g. 'solid slab = plane (...);'
algebraic3d
solid box = orthobrick (0, 0, 0; 1, 1, 1);
solid slab = plane (0, 0, 0.5; 0, 0, 1) and plane (0, 0, 0.2; 0, 0, -1);
tlo box slab;
