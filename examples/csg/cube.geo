# unit-ish cube of edge 10 as an orthobrick: 8 crosspoints, 12 edges
algebraic3d
solid cube = orthobrick (0, 0, 0; 10, 10, 10) -maxh=2;
tlo cube;
