# CHECK: 3:11: error: `revolution` is not supported yet
algebraic3d
solid a = revolution (0, 0, 0; 1, 0, 0; prof);
tlo a;
