# Netgen's singular edge: the mesh is graded geometrically towards it. An
# L-shaped prism whose re-entrant edge x = y = 1 (where the gradient of a
# potential blows up) is marked: the layers of elements around it shrink
# by the factor 0.5 from one to the next, 3 times (the finest h is h / 8).
# Volume 3.
algebraic3d
solid big = orthobrick (0, 0, 0; 2, 2, 1);
solid notch = orthobrick (1, 1, -1; 3, 3, 2);
solid lshape = big and not notch;
solid px = plane (1, 1, 0; 1, 0, 0);
solid py = plane (1, 1, 0; 0, 1, 0);
singular edge 0.5 px py;
tlo lshape;
