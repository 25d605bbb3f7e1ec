# Netgen's polyhedron (p1; p2; ...;; t1; t2; ...): corners, then triangles
# by their 1-based corners, each with its normal (b - a) x (c - a) pointing
# outwards. An L-shaped prism (not convex: written as a union of
# intersections of its face planes' half spaces) and Netgen's manual
# tetrahedron beside it. Volume 3 + 1/6.
algebraic3d
solid lprism = polyhedron (
  0, 0, 0; 2, 0, 0; 2, 1, 0; 1, 1, 0; 1, 2, 0; 0, 2, 0;
  0, 0, 1; 2, 0, 1; 2, 1, 1; 1, 1, 1; 1, 2, 1; 0, 2, 1;;
  4, 6, 5; 4, 1, 6; 4, 2, 1; 4, 3, 2;
  10, 11, 12; 10, 12, 7; 10, 7, 8; 10, 8, 9;
  1, 2, 8; 1, 8, 7; 2, 3, 9; 2, 9, 8; 3, 4, 10; 3, 10, 9;
  4, 5, 11; 4, 11, 10; 5, 6, 12; 5, 12, 11; 6, 1, 7; 6, 7, 12);
solid tet = polyhedron (3, 0, 0; 4, 0, 0; 3, 1, 0; 3, 0, 1;; 1, 3, 2; 1, 4, 3; 1, 2, 4; 2, 3, 4);
tlo lprism;
tlo tet;
