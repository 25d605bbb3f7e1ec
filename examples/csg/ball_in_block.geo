# two domains: a ball inside a block, and the block minus the ball
algebraic3d
solid block = orthobrick (-10, -10, -10; 10, 10, 10);
solid ball = sphere (0, 0, 0; 5) -maxh=1;
solid rest = block and not ball;
tlo rest -transparent;
tlo ball -col=[0, 0, 1];
