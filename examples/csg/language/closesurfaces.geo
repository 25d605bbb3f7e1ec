# identify closesurfaces: a slab 0.05 thick between two planes becomes a
# layer of prisms, as in Netgen: one prism over each triangle of the
# bottom, the four sides strips of quads 0.05 tall. Volume: 1 * 1 * 0.05.
algebraic3d
solid bottom = plane (0, 0, 0; 0, 0, -1);
solid top = plane (0, 0, 0.05; 0, 0, 1);
solid slab = orthobrick (0, 0, -1; 1, 1, 1) and bottom and top;
identify closesurfaces bottom top;
tlo slab;
