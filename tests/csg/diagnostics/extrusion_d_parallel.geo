# d fixes the profile's y axis normal to the path: it must not be along it.
# CHECK: 6:22: error: extrusion: curve3d 'path': d (0, 0, 2) is parallel to the path: it fixes no direction of the profile
algebraic3d
curve2d prof = (3; 1, 0; 1, 1; 0, 1; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);
curve3d path = (2; 0, 0, 0; 0, 0, 1; 1; 2, 1, 2);
solid a = extrusion (path; prof; 0, 0, 2);
tlo a;
