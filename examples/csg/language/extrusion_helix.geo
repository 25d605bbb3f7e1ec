# extrusion (path; profile; d) along a rising path whose profile twists:
# one turn of four circular arcs (3-point splines of equal legs) in four
# tilted planes about the corners (4, -4, 0), (4, 4, 6), (-4, 4, 12),
# (-4, -4, 18) of a rising square, G1 at the joints, between two lines
# along x at z = 0 and z = 18. With d = z the profile's y axis is z made
# normal to the tangent, so it tilts as the path climbs and levels off.
# The profile: a hexagon about the path (area 1.68, centroid on the path),
# clockwise (the only way Netgen 6.2 meshes profiles).
# The bricks cut the two lines across at x = -1.5 and x = 3.5 (normal
# planes of the path; Netgen leaves an open path's ends open): the volume
# is the area times the path length between them (the tube map's
# Jacobian is 1 - u kX - v kY, whose mean over a profile centred on the
# path is 1), 1.68 (1.5 + 2 pi + 8.7464 * 1.2025 + 5.8310 * 1.2025 + 1.5)
# = 60.87930.
algebraic3d
curve2d hex = (6; 0.8, 0; 0.4, -0.7; -0.4, -0.7; -0.8, 0; -0.4, 0.7; 0.4, 0.7;
  6; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 5; 2, 5, 6; 2, 6, 1);
curve3d climb = (11; -3, -4, 0; 0, -4, 0; 4, -4, 0; 4, -0.8, 2.4; 4, 4, 6; -0.8, 4, 9.6;
  -4, 4, 12; -4, 0.8, 14.4; -4, -4, 18; 2, -4, 18; 5, -4, 18;
  6; 2, 1, 2; 3, 2, 3, 4; 3, 4, 5, 6; 3, 6, 7, 8; 3, 8, 9, 10; 2, 10, 11);
solid lowcut = orthobrick (-5, -6, -2; -1.5, -2, 2);
solid highcut = orthobrick (3.5, -6, 16; 6, -2, 20);
solid helix = extrusion (climb; hex; 0, 0, 1) and not lowcut and not highcut;
tlo helix;
