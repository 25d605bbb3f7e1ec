# The path of an extrusion must be a curve3d defined in the file.
# CHECK: 6:22: error: undefined curve3d 'pth'; did you mean 'path'?
algebraic3d
curve2d prof = (3; 1, 0; 1, 1; 0, 1; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);
curve3d path = (2; 0, 0, 0; 0, 0, 1; 1; 2, 1, 2);
solid a = extrusion (pth; prof; 1, 0, 0);
tlo a;
