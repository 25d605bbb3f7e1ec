# A line reaching the axis at an angle makes a cone tip: not read yet.
# CHECK: 5:41: error: revolution: curve2d 'prof': segment 1 meets the axis at an angle or is not symmetric about it (a tip): not supported yet
algebraic3d
curve2d prof = (3; 0, 0; 1, 1; 1, 0; 2; 2, 1, 2; 2, 2, 3);
solid a = revolution (0, 0, 0; 1, 0, 0; prof);
tlo a;
