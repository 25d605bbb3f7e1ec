# identify closesurfaces: a slab 0.05 thick between two planes. Netgen puts
# a prism layer in such a gap; we mesh tets, and the identification gives
# both planes h at most their distance, so the gap has elements across it
# instead of flat tets of the global h. Volume: 1 * 1 * 0.05.
algebraic3d
solid bottom = plane (0, 0, 0; 0, 0, -1);
solid top = plane (0, 0, 0.05; 0, 0, 1);
solid slab = orthobrick (0, 0, -1; 1, 1, 1) and bottom and top;
identify closesurfaces bottom top;
tlo slab;
