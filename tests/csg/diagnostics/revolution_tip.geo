# A spline reaching the axis at an angle makes a tip of no cone: not read
# yet (a line at an angle is a cone's tip: revolution_cone.geo).
# CHECK: 6:41: error: revolution: curve2d 'prof': segment 1 is a spline meeting the axis at an angle or not symmetric about it (a tip of no cone): not supported yet
algebraic3d
curve2d prof = (4; 0, 0; 0.5, 1; 1, 1; 1, 0; 2; 3, 1, 2, 3; 2, 3, 4);
solid a = revolution (0, 0, 0; 1, 0, 0; prof);
tlo a;
