# CHECK: 3:20: error: unknown primitive `orthobrik`; did you mean `orthobrick`?
algebraic3d
solid cube = (not  orthobrik (0, 0, 0; 1, 1, 1));
tlo cube;
