# The profile of an extrusion must be a closed curve.
# CHECK: 6:28: error: extrusion: curve2d 'prof': the curve is not closed: segment 2 ends at point 3, segment 1 starts at point 1
algebraic3d
curve2d prof = (3; 1, 0; 1, 1; 0, 1; 2; 2, 1, 2; 2, 2, 3);
curve3d path = (2; 0, 0, 0; 0, 0, 1; 1; 2, 1, 2);
solid a = extrusion (path; prof; 1, 0, 0);
tlo a;
