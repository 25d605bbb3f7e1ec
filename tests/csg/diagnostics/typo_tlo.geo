# CHECK: 4:1: error: unknown keyword `tol`; did you mean `tlo`?
algebraic3d
solid a = sphere (0, 0, 0; 1);
tol a;
