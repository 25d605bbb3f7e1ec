algebraic3d
# a cylinder (axis y = 1, z = 3, radius 1) lying on the top face z = 2 of a box: tangent along a segment
solid c = cylinder(-1, 1, 3; 5, 1, 3; 1) and plane(0, 0, 0; -1, 0, 0) and plane(4, 0, 0; 1, 0, 0);
solid s = orthobrick(0, 0, 0; 4, 2, 2) or c;
tlo s;
