algebraic3d
# A post on a brick, its foot a singular edge (the size graded down to h / 8
# there, slope 0.5): at h 0.109 a lattice core of the brick left a shell
# that the front got stuck in near the foot (see degenerate_volume_test.cpp).
solid blk = orthobrick (0, 0, 0; 2, 1.5, 0.5);
solid post = cylinder (0.5, 0.75, 0; 0.5, 0.75, 1; 0.3)
	and plane (0, 0, 0.2; 0, 0, -1)
	and plane (0, 0, 1; 0, 0, 1);
solid body = blk or post;
tlo body;
singular edge blk post;
