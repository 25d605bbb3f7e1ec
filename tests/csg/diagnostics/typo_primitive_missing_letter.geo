# CHECK: 3:11: error: unknown primitive `elipticcylinder`; did you mean `ellipticcylinder`?
algebraic3d
solid a = elipticcylinder (0, 0, 0; 1, 0, 0; 0, 2, 0) and sphere (0, 0, 0; 3);
tlo a;
