# revolution of a curve that ends on the axis at both ends (closed along
# the axis): a vase-shaped solid turned about the axis from (0, 0, 0)
# towards (1, 1, 1), its length along the axis measured from p1. A bottom
# disc (plane, 1-2), a bulge (rational quadratic spline 2-3-4), a flaring
# cone (4-5) and a top disc (plane, 5-6); where a segment meets the axis it
# must do so at a right angle (here both are planes). Three circle edges.
algebraic3d

curve2d profile = (6;
    0, 0;
    0, 1;
    1, 1.8;
    2, 0.8;
    3, 1.2;
    3, 0;
    4;
    2, 1, 2;
    3, 2, 3, 4;
    2, 4, 5;
    2, 5, 6);

solid vase = revolution (0, 0, 0; 1, 1, 1; profile);

tlo vase;
