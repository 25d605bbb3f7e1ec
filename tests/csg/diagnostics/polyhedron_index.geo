# CHECK: 3:11: error: polyhedron: triangle 4 names a point that does not exist (points are numbered from 1 to 4)
algebraic3d
solid t = polyhedron (0,0,0; 1,0,0; 0,1,0; 0,0,1;; 1,3,2; 1,4,3; 1,2,4; 2,3,5);
tlo t;
