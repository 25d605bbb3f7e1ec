# CHECK: 5:19: error: -tlo needs a tlo number (1 for the first tlo)
algebraic3d
solid a = orthobrick (0, 0, 0; 1, 1, 1);
solid b = plane (0, 0, 0; 0, 0, -1);
singular edge a b -tlo=0.5;
tlo a;
