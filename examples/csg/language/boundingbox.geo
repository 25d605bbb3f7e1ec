# Netgen's boundingbox: a square prism turned by 45 degrees about z (its
# cross-section has the corners (+-1, 0) and (0, +-1)), made of planes that
# interval rules cannot bound in x and y; the box is where it is examined.
# Volume: area 2 times height 1 = 2.
algebraic3d
boundingbox (-2, -2, -1; 2, 2, 1);
solid prism = plane (1, 0, 0; 1, 1, 0) and plane (-1, 0, 0; -1, -1, 0)
          and plane (0, 1, 0; -1, 1, 0) and plane (0, -1, 0; 1, -1, 0)
          and plane (0, 0, 0.5; 0, 0, 1) and plane (0, 0, -0.5; 0, 0, -1);
tlo prism;
