# The stadium path of extrusion_stadium.geo with d = (0, 1, 1), at 45
# degrees to the path's plane: along the lines the profile leans inwards
# (y = -2) or outwards (y = 2) by 45 degrees, at the half circles' apexes
# it stands upright, the frame twisting between (csg/sweep3d.h). A
# rectangle 0.6 x 0.4 centred on the path: the tube map's Jacobian
# 1 - u kX - v kY has mean 1 over it, so the volume is A L = 0.24 (6 + 4 pi)
# = 4.455929.
algebraic3d

curve2d rectangle = (4;
    -0.3, -0.2;
    -0.3, 0.2;
    0.3, 0.2;
    0.3, -0.2;
    4;
    2, 1, 2;
    2, 2, 3;
    2, 3, 4;
    2, 4, 1);

curve3d stadium = (10;
    -1.5, -2, 0;
    1.5, -2, 0;
    3.5, -2, 0;
    3.5, 0, 0;
    3.5, 2, 0;
    1.5, 2, 0;
    -1.5, 2, 0;
    -3.5, 2, 0;
    -3.5, 0, 0;
    -3.5, -2, 0;
    6;
    2, 1, 2;
    3, 2, 3, 4;
    3, 4, 5, 6;
    2, 6, 7;
    3, 7, 8, 9;
    3, 9, 10, 1);

solid track = extrusion (stadium; rectangle; 0, 1, 1);

tlo track;
