# CHECK: 2:1: error: unknown keyword `algebraic`; did you mean `algebraic3d`?
algebraic
solid a = sphere (0, 0, 0; 1);
tlo a;
