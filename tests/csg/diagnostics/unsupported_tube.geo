# Netgen 6.2 knows the word but refuses it ("unknown primary tube").
# CHECK: 4:11: error: `tube` is not supported: Netgen 6.2 reserves it but gives it no meaning (its parser refuses it too)
algebraic3d
solid a = tube (0, 0, 0; 1, 0, 0; 0.5) and orthobrick (-5, -5, -5; 5, 5, 5);
tlo a;
