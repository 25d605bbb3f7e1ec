# CHECK: 7:35: error: -reflevels needs an integer from 0 to 6
algebraic3d
solid bottom = plane (0, 0, 0; 0, 0, -1);
solid top = plane (0, 0, 0.05; 0, 0, 1);
solid slab = orthobrick (0, 0, -1; 1, 1, 1) and bottom and top;
tlo slab;
identify closesurfaces bottom top -reflevels=1.5;
