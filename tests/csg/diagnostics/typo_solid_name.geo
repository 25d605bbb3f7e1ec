# CHECK: 5:5: error: undefined solid 'cbue'; did you mean 'cube'?
algebraic3d
solid cube = orthobrick (0, 0, 0; 1, 1, 1);
solid ball = sphere (0, 0, 0; 1);
tlo cbue;
