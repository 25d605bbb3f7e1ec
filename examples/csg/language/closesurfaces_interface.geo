# identify closesurfaces where the layer meets tets through its sides: a
# thin plate inside a box. A prism's quad side would face two tet
# triangles, so the layer is split into tets (each quad cut by the diagonal
# from its smallest vertex number, each prism into the three tets that cut
# implies) and the box's tets meet them face to face. Netgen puts pyramids
# there instead.
algebraic3d
solid bottom = plane (0, 0, 0.4; 0, 0, -1);
solid top = plane (0, 0, 0.45; 0, 0, 1);
solid plate = orthobrick (0.25, 0.25, -1; 0.75, 0.75, 1) and bottom and top;
solid box = orthobrick (0, 0, 0; 1, 1, 1) and not plate;
tlo plate -col=[1,0,0];
tlo box;
identify closesurfaces bottom top;
