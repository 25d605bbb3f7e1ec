# A block of water with a steel ball in it: named boundaries (-bcname on the
# solids whose surfaces they name), two materials (-material on the tlos)
# and colours (-col), in Netgen's algebraic3d. The inlet and outlet planes
# are the block's x faces (a surface is stored once), so they keep the bc
# and name of the solid that names them first; the block's other faces are
# the walls.
algebraic3d
solid inlet = plane (0, 0, 0; -1, 0, 0) -bc=1 -bcname=inlet;
solid outlet = plane (20, 0, 0; 1, 0, 0) -bc=2 -bcname=outlet;
solid block = orthobrick (0, 0, 0; 20, 10, 10) and inlet and outlet -bc=3 -bcname=wall;
solid ball = sphere (10, 5, 5; 3) -bc=4 -bcname=ball_surface;
solid water = block and not ball;
tlo water -material=water -col=[0, 0, 1];
tlo ball -material=steel -col=[0.6, 0.6, 0.6];
