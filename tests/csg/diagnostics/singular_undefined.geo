# CHECK: 4:19: error: undefined solid 'cbue'; did you mean 'cube'?
algebraic3d
solid cube = orthobrick (0, 0, 0; 1, 1, 1);
singular face 0.5 cbue;
tlo cube;
