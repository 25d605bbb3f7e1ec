# The four corners lie in one plane (p4 = p2 + p3 - p1).
# CHECK: 4:11: error: brick: p1, p2, p3 and p4 lie in one plane (the brick has no volume)
algebraic3d
solid a = brick (0, 0, 0; 1, 0, 0; 0, 1, 0; 1, 1, 0);
tlo a;
