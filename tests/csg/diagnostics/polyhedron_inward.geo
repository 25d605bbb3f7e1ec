# CHECK: 3:11: error: polyhedron: the triangles enclose no volume or are oriented inwards (their normals must point outwards)
algebraic3d
solid t = polyhedron (0,0,0; 1,0,0; 0,1,0; 0,0,1;; 1,2,3; 1,3,4; 1,4,2; 2,4,3);
tlo t;
