# CHECK: 4:28: error: undefined constant `rad`; did you mean `rd`?
algebraic3d
define constant rd = 0.5;
solid a = sphere (0, 0, 0; rad);
tlo a;
