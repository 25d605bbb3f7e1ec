# A spline reaching the axis at a right angle but not symmetric about it
# makes a ridge: not read yet (at an angle it is a tip: revolution_ogive.geo).
# CHECK: 6:41: error: revolution: curve2d 'prof': segment 1 is a spline meeting the axis at a right angle but not symmetric about it (a ridge): not supported yet
algebraic3d
curve2d prof = (4; 0, 0; 0, 1; 1, 1.5; 1, 0; 2; 3, 1, 2, 3; 2, 3, 4);
solid a = revolution (0, 0, 0; 1, 0, 0; prof);
tlo a;
