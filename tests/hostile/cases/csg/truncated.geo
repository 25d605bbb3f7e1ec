algebraic3d
solid cube = orthobrick (0, 0, 0; 10, 10