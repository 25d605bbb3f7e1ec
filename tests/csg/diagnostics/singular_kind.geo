# CHECK: 4:10: error: singular needs edge, face or point, found `line`
algebraic3d
solid a = orthobrick (0, 0, 0; 1, 1, 1);
singular line a a;
tlo a;
