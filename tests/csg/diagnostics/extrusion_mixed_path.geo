# An open path of a line and an arc (tangent, so no kink): not read yet
# (closed ones are: extrusion_stadium.geo).
# CHECK: 7:22: error: extrusion: curve3d 'path': an open path of lines and arcs, or of arcs of different circles, is not supported yet (closed ones are, and open straight or one-circle paths)
algebraic3d
curve2d prof = (3; 0.1, 0; 0.3, 0; 0.1, 0.2; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);
curve3d path = (4; 0, -2, 0; 0, 0, 0; 0, 1, 0; 1, 1, 0; 2; 2, 1, 2; 3, 2, 3, 4);
solid a = extrusion (path; prof; 0, 0, 1);
tlo a;
