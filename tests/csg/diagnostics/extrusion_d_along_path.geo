# Netgen's frame takes the profile's y axis from d made normal to the
# path's tangent: where the tangent is along d it fixes nothing.
# CHECK: 7:22: error: extrusion: curve3d 'path': d (0, 1, 0) is parallel to the path at (1, 0, 0) (segment 1): it fixes no direction of the profile there
algebraic3d
curve2d prof = (3; 0.1, 0; 0.3, 0; 0.1, 0.2; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);
curve3d path = (3; 1, 0, 0; 1, 1, 0; 0, 1, 0; 1; 3, 1, 2, 3);
solid a = extrusion (path; prof; 0, 1, 0);
tlo a;
