# identify closeedges on closed edges (circles): a cup, a disc of radius
# 1.1 and height 0.5 under a wall 0.1 thick up to z = 1. Its top face
# (z = 1) is the annulus between the circle on the inner wall (radius 1)
# and the circle on the outer one (radius 1.1); the points of the outer
# circle are the nearest images of the inner circle's (radial), the image
# nearest the outer circle's own vertex replaced by it, and the annulus is
# one layer of triangles across (Netgen: of quadrilaterals).
# Volume: pi 1.21 0.5 + pi (1.21 - 1) 0.5 = 0.71 pi.
algebraic3d
solid top = plane (0, 0, 1; 0, 0, 1);
solid inner = cylinder (0, 0, 0; 0, 0, 1; 1);
solid outer = cylinder (0, 0, 0; 0, 0, 1; 1.1);
solid cup = outer and top and plane (0, 0, 0; 0, 0, -1)
        and not (inner and plane (0, 0, 0.5; 0, 0, -1));
tlo cup;
identify closeedges top inner outer;
