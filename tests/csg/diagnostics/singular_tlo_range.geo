# -tlo=N numbers the tlos from 1 in the order of the file.
# CHECK: 6:1: error: singular edge: -tlo=2 names no tlo (the file has 1)
algebraic3d
solid a = orthobrick (0, 0, 0; 1, 1, 1);
solid b = plane (0, 0, 0; 0, 0, -1);
singular edge a b -tlo=2;
tlo a;
