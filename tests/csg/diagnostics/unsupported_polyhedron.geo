# CHECK: 3:15: error: `polyhedron` is not supported yet
algebraic3d
solid tet =   polyhedron (0,0,0; 1,0,0; 0,1,0; 0,0,1;; 1,3,2; 1,4,3; 1,2,4; 2,3,4);
tlo tet;
