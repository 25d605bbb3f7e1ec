# identify periodic: the faces x = 0 and x = 2 of a box with a round hole
# along x (off the centre, so the faces' meshes have no symmetry to lean on)
# get the same mesh, node for node: x on `left` is x + (2, 0, 0) on `right`.
# Volume: 2 * 1 * 1 - pi * 0.3^2 * 2 = 2 - 0.18 pi.
algebraic3d
solid left = plane (0, 0, 0; -1, 0, 0);
solid right = plane (2, 0, 0; 1, 0, 0);
solid box = left and right
        and plane (0, 0, 0; 0, -1, 0) and plane (0, 1, 0; 0, 1, 0)
        and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 1; 0, 0, 1);
solid hole = cylinder (-1, 0.45, 0.55; 3, 0.45, 0.55; 0.3);
solid cell = box and not hole;
identify periodic left right;
tlo cell;
