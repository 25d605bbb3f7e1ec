# A constant is known from its definition on.
# CHECK: 4:28: error: undefined constant `r`
algebraic3d
solid a = sphere (0, 0, 0; r);
define constant r = 0.5;
tlo a;
