# CHECK: 4:1: error: unknown keyword `sold`; did you mean `solid`?
algebraic3d
solid a = sphere (0, 0, 0; 1);
sold b = sphere (0, 0, 0; 2);
tlo a;
