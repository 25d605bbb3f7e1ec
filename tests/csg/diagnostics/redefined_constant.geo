# CHECK: 4:17: error: redefinition of constant `r` (first defined at 3:17)
algebraic3d
define constant r = 0.5;
define constant r = 1;
solid a = sphere (0, 0, 0; r);
tlo a;
