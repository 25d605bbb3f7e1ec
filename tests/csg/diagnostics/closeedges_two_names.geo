# identify closeedges names the facet and the two surfaces whose edges with
# it are close (Netgen's CloseEdgesIdentification: facet, s1, s2).
# CHECK: 8:10: error: identify closeedges needs three solids: identify closeedges FACET S1 S2;
algebraic3d
solid a = plane (0, 0, 0; -1, 0, 0);
solid b = plane (1, 0, 0; 1, 0, 0);
solid c = a and b and orthobrick (-1, 0, 0; 2, 1, 1);
identify closeedges a b;
tlo c;
