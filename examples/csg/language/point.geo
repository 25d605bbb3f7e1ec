# Netgen's point (x, y, z): the mesh has a vertex there. Here points
# strictly inside a tlo (on faces and edges: point_surface.geo): the volume
# stage makes each one a vertex of the tet mesh (and the improvement
# leaves it in place). A cube with two points inside; volume 8.
algebraic3d
solid cube = orthobrick (-1, -1, -1; 1, 1, 1);
point (0.123, 0.456, -0.321);
point (-0.5, 0.25, 0.75);
tlo cube;
