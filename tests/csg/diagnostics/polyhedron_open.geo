# CHECK: 3:15: error: polyhedron: the triangles do not form a closed, consistently oriented surface (edge p1-p2)
algebraic3d
solid tet =   polyhedron (0,0,0; 1,0,0; 0,1,0; 0,0,1;; 1,3,2; 1,4,3; 1,2,4; 1,2,4);
tlo tet;
