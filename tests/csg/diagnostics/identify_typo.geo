# CHECK: 7:10: error: unknown identification `periodik`; did you mean `periodic`?
algebraic3d
solid a = plane (0, 0, 0; -1, 0, 0);
solid b = plane (1, 0, 0; 1, 0, 0);
solid c = a and b and orthobrick (-1, 0, 0; 2, 1, 1);
tlo c;
identify periodik a b;
