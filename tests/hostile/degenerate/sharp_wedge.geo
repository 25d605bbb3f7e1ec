algebraic3d
# a 5 degree wedge: z >= 0 and z <= x tan(5 deg), cut by a box
solid s = orthobrick(0, 0, 0; 1, 1, 1) and plane(0, 0, 0; -0.087155742747658, 0, 0.996194698091746);
tlo s;
