# identify closeedges FACET S1 S2: the edges of the facet with S1 and with
# S2 are close. A wedge whose top face (z = 1) is a strip 0.1 to 0.3 wide
# between the edge on the plane x = 0 and the edge on a slanted side; the
# points of the second edge are the nearest images of the first's, and the
# strip is one layer of triangles across (Netgen: of quadrilaterals).
# Volume: the cross-section at y is 0.6 + 0.1 y, so 1.4 over y in [0, 2].
algebraic3d
solid top = plane (0, 0, 1; 0, 0, 1);
solid left = plane (0, 0, 0; -1, 0, 0);
solid slant = plane (0.1, 0, 1; 1, -0.1, 1);
solid wedge = top and left and slant and plane (0, 0, 0; 0, 0, -1)
          and plane (0, 0, 0; 0, -1, 0) and plane (0, 2, 0; 0, 1, 0);
tlo wedge;
identify closeedges top left slant;
