# A path with a corner: the swept profile would fold onto itself there.
# CHECK: 6:22: error: extrusion: curve3d 'path': segments 1 and 2 meet at an angle of 90 degrees at point 2: the profile cannot follow a kink
algebraic3d
curve2d prof = (3; 1, 0; 1, 1; 0, 1; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);
curve3d path = (3; 0, 0, 0; 0, 0, 2; 2, 0, 2; 2; 2, 1, 2; 2, 2, 3);
solid a = extrusion (path; prof; 1, 0, 0);
tlo a;
