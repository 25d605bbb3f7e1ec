# CHECK: 7:35: error: identify closesurfaces: -direction must be along the planes' normal (prisms oblique to the planes are not supported)
algebraic3d
solid bottom = plane (0, 0, 0; 0, 0, -1);
solid top = plane (0, 0, 0.05; 0, 0, 1);
solid slab = orthobrick (0, 0, -1; 1, 1, 1) and bottom and top;
tlo slab;
identify closesurfaces bottom top -direction=[1,0,1];
