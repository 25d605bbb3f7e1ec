# CHECK: 3:46: error: unknown primitive `shpere`; did you mean `sphere`?
algebraic3d
solid a = cylinder (0, 0, 0; 0, 0, 1; 1) and shpere (0, 0, 0; 2);
tlo a;
