# singular edge ... -tlo=N: only the parts of the edge on the boundary of
# the N-th tlo are refined. Two unit cubes side by side share their top and
# front planes, so the edge between them (y = 0, z = 1) runs along both,
# x from 0 to 2; -tlo=2 refines only its half on the second cube, x from 1
# to 2. Volume 2.
algebraic3d
solid left = orthobrick (0, 0, 0; 1, 1, 1);
solid right = orthobrick (1, 0, 0; 2, 1, 1);
solid top = plane (0, 0, 1; 0, 0, 1);
solid front = plane (0, 0, 0; 0, -1, 0);
tlo left;
tlo right;
singular edge top front -factor=0.5 -tlo=2;
