# One spline with a tip on the axis at both ends (a lens): one surface
# with two singular points, not read yet.
# CHECK: 6:41: error: revolution: curve2d 'prof': segment 1 is a spline with a tip on the axis at both ends (one surface, two singular points): not supported yet
algebraic3d
curve2d prof = (3; 0, 0; 1, 1; 2, 0; 1; 3, 1, 2, 3);
solid a = revolution (0, 0, 0; 1, 0, 0; prof);
tlo a;
