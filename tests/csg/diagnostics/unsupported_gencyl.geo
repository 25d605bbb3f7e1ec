# Netgen 6.2 knows the word but refuses it ("unknown primary gencyl").
# CHECK: 4:35: error: `gencyl` is not supported: Netgen 6.2 reserves it but gives it no meaning (its parser refuses it too)
algebraic3d
solid a = sphere (0, 0, 0; 1) and gencyl (c; 0, 0, 0; 1, 0, 0; 0, 1, 0);
tlo a;
