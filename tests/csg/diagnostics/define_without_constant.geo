# CHECK: 3:8: error: syntax error, unexpected name, expecting constant
algebraic3d
define r = 0.5;
solid a = sphere (0, 0, 0; r);
tlo a;
