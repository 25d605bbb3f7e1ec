# A spline reaching the axis at a right angle, not symmetric about it, is a
# cap when its distance from the axis grows along it (revolution_ridge.geo);
# this one turns back towards the axis (control radius 1.5 above its far
# end's 1): not read yet (at an angle it is a tip: revolution_ogive.geo).
# CHECK: 8:41: error: revolution: curve2d 'prof': segment 1 is a spline meeting the axis at a right angle, not symmetric about it, whose distance from the axis does not grow along it (a graph over the radius is needed): not supported yet
algebraic3d
curve2d prof = (4; 0, 0; 0, 1.5; 1, 1; 1, 0; 2; 3, 1, 2, 3; 2, 3, 4);
solid a = revolution (0, 0, 0; 1, 0, 0; prof);
tlo a;
