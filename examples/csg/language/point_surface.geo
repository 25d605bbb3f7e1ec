# Netgen's point (x, y, z) on the boundary: a point on a face becomes a
# vertex of the surface mesh, one on an edge a vertex of the edge mesh
# too (and so of the tet mesh). A cube with a point on its top face, one
# on the edge y = z = -1 and one on the interface of the two halves of a
# box split at x = 1 (two tlos); volume 8 + 4.
algebraic3d
solid cube = orthobrick (-1, -1, -1; 1, 1, 1);
solid side = orthobrick (1, -1, -1; 2, 1, 1);
point (0.123, 0.456, 1);
point (0.3, -1, -1);
point (1, 0.2, -0.35);
tlo cube;
tlo side;
