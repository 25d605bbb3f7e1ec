# revolution with cone tips on the axis: the parallelogram (0, 0), (1, 1),
# (4, 1), (3, 0) (clockwise, closed along the axis from (3, 0) to (0, 0))
# turned about the axis from (0, 0, 0) towards (1, 2, 2). Segment 1 reaches
# the axis at 45 degrees: a cone tip, the solid inside the cone (a pencil's
# point); segment 3 too, the solid outside its cone (a conical dimple in
# the back end). Each tip is the apex of a circular cone, a singular point
# of the surface (as for the `cone` primitive); between them a cylinder of
# radius 1. Volume 2 pi A rbar = 2 pi 3 (1/2) = 3 pi (Pappus).
algebraic3d

curve2d pencil = (4;
    0, 0;
    1, 1;
    4, 1;
    3, 0;
    3;
    2, 1, 2;
    2, 2, 3;
    2, 3, 4);

solid p = revolution (0, 0, 0; 1, 2, 2; pencil);

tlo p;
