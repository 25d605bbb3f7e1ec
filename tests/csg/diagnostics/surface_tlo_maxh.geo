# -maxh on a surface tlo is not read (the surface's solid carries it).
# CHECK: 6:5: error: -maxh on a surface tlo is not read: give it on its surface's solid ('solid mid = ... -maxh=H;')
algebraic3d
solid box = orthobrick (0, 0, 0; 1, 1, 1);
solid mid = plane (0, 0, 0.5; 0, 0, 1);
tlo box mid -maxh=0.1;
