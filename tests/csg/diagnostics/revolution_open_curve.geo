# A curve that ends off the axis bounds no region of the half plane.
# CHECK: 5:41: error: revolution: curve2d 'prof': the curve is neither closed nor ends on the axis (y = 0) at both ends
algebraic3d
curve2d prof = (3; 1, 0; 1, 1; 0, 1; 2; 2, 1, 2; 2, 2, 3);
solid a = revolution (0, 0, 0; 1, 0, 0; prof);
tlo a;
