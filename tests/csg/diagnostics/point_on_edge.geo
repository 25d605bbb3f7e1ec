# Points on faces and edges are not read yet (they would be surface vertices).
# CHECK: 5:1: error: point (0.5, 0, 0) lies on the boundary of tlo 'c': only points inside a tlo are supported yet
algebraic3d
solid c = orthobrick (0, 0, 0; 1, 1, 1);
point (0.5, 0, 0);
tlo c;
