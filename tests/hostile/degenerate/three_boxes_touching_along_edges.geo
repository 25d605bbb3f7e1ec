algebraic3d
# three unit boxes in a zigzag column: the middle one touches the lower along the edge x = 1, z = 1 and the upper along x = 1, z = 2
solid s = orthobrick(0, 0, 0; 1, 1, 1) or orthobrick(1, 0, 1; 2, 1, 2) or orthobrick(0, 0, 2; 1, 1, 3);
tlo s;
