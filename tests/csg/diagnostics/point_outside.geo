# CHECK: 4:1: error: point (2, 0, 0) lies outside every tlo
algebraic3d
solid c = orthobrick (0, 0, 0; 1, 1, 1);
point (2, 0, 0);
tlo c;
