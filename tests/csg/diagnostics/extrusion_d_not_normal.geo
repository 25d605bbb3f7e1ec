# Along an arc, d must be normal to the arc's plane (the frame then only
# turns about the circle's axis); a profile twisting along it is not read.
# CHECK: 7:22: error: extrusion: curve3d 'path': d (1, 0, 1) is not normal to the plane of the path's circle: a profile turning about the path is not supported yet
algebraic3d
curve2d prof = (3; 0.1, 0; 0.3, 0; 0.1, 0.2; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);
curve3d path = (3; 1, 0, 0; 1, 1, 0; 0, 1, 0; 1; 3, 1, 2, 3);
solid a = extrusion (path; prof; 1, 0, 1);
tlo a;
