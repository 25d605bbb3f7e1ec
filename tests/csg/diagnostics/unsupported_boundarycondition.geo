# CHECK: 5:3: error: `boundarycondition` is not supported yet
algebraic3d
solid a = orthobrick (0, 0, 0; 1, 1, 1);
solid b = orthobrick (1, 0, 0; 2, 1, 1);
  boundarycondition a b 3;
tlo a; tlo b;
