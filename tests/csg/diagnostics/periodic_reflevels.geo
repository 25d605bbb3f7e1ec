# CHECK: 6:20: error: identify periodic takes no flags (-reflevels, -tlo and -direction are of closesurfaces)
algebraic3d
solid bottom = plane (0, 0, 0; 0, 0, -1);
solid top = plane (0, 0, 1; 0, 0, 1);
solid slab = orthobrick (0, 0, -1; 1, 1, 1) and bottom and top;
tlo slab; identify periodic bottom top -reflevels=1;
