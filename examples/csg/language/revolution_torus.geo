# revolution of a smooth closed curve: a circle of radius 0.5 about (0, 2)
# from four spline quarters (each an exact arc by its weight), turned about
# the x axis: a torus with R = 2, r = 0.5, as one surface without edges.
# Volume 2 pi^2 R r^2 = pi^2. (Netgen 6.2 meshes nothing here: it finds no
# edge on the surface.)
algebraic3d

curve2d circle = (8;
    0.5, 2;
    0.5, 1.5;
    0, 1.5;
    -0.5, 1.5;
    -0.5, 2;
    -0.5, 2.5;
    0, 2.5;
    0.5, 2.5;
    4;
    3, 1, 2, 3;
    3, 3, 4, 5;
    3, 5, 6, 7;
    3, 7, 8, 1);

solid ring = revolution (0, 0, 0; 1, 0, 0; circle);

tlo ring;
