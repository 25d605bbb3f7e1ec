algebraic3d
# a cylinder (axis y = 1, z = 3, radius 1) lying on the top face z = 2 of a box and reaching beyond it: tangent along a segment that ends on the box's edges
solid c = cylinder(-1, 1, 3; 5, 1, 3; 1) and plane(-1, 0, 0; -1, 0, 0) and plane(5, 0, 0; 1, 0, 0);
solid s = orthobrick(0, 0, 0; 4, 2, 2) or c;
tlo s;
