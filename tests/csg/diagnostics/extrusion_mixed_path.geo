# An open path of a line and three quarters of a circle: its end plane
# (x = -1, facing +x) cuts the line's part of the tube.
# CHECK: 7:28: error: extrusion: curve2d 'prof': the path turns back across the plane at one of its ends: an open path's tube must lie between its end planes
algebraic3d
curve2d prof = (3; 0.1, 0; 0.3, 0; 0.1, 0.2; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);
curve3d path = (8; 0, -2, 0; 0, 0, 0; 0, 1, 0; -1, 1, 0; -2, 1, 0; -2, 0, 0; -2, -1, 0; -1, -1, 0; 4; 2, 1, 2; 3, 2, 3, 4; 3, 4, 5, 6; 3, 6, 7, 8);
solid a = extrusion (path; prof; 0, 0, 1);
tlo a;
