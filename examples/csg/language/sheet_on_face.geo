# Surface tlos on faces of the volume mesh: the part of a face inside the
# surface tlo's solid is a face of its own (its bc, name, colour), bounded
# by the solid's curves on it, which split the face there.
# Two blocks stacked, [0, 2] x [0, 1] x [0, 1] and on it [0, 2] x [0, 1] x [1, 2]:
# a disc of radius 0.3 about (1, 0.5) marked on the interface z = 1
# between them (domains 1 | 2), and the strip x > 1.5 of the top z = 2.
algebraic3d
solid lower = orthobrick (0, 0, 0; 2, 1, 1);
solid upper = orthobrick (0, 0, 1; 2, 1, 2);
solid mid = plane (0, 0, 1; 0, 0, 1);
solid top = plane (0, 0, 2; 0, 0, 1);
solid disc = cylinder (1, 0.5, -1; 1, 0.5, 3; 0.3) and plane (0, 0, 0.5; 0, 0, -1) and mid;
solid strip = orthobrick (1.5, 0, 1.5; 2, 1, 2);
tlo lower;
tlo upper;
tlo disc mid -bcname=disc -col=[1, 0, 0];
tlo strip top -bc=20 -bcname=strip;
