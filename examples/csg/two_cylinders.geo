# Steinmetz solid: two equal cylinders crossing at right angles. Its edges
# are two ellipses in the planes x = y and x = -y that touch at (0, 0, +-10),
# where both cylinders have the same normal: degenerated points (section 3.3)
# with two tangents each.
algebraic3d
solid cx = cylinder (-1, 0, 0; 1, 0, 0; 10);
solid cy = cylinder (0, -1, 0; 0, 1, 0; 10);
solid both = cx and cy;
tlo both;
