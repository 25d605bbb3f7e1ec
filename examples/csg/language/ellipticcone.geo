# Netgen's ellipticcone (a; vl; vs; h; r): the ellipse with semi-axes
# vl = (2, 0, 0) and vs = (0, 1, 0) at a = 0 shrinks along vl x vs = +z to
# r = 0.5 of its size at height h = 3; cut by z = 0 and z = 3.
# Volume pi |vl| |vs| h (1 + r + r^2) / 3 = 3.5 pi.
algebraic3d
solid frustum = ellipticcone (0, 0, 0; 2, 0, 0; 0, 1, 0; 3; 0.5)
            and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 3; 0, 0, 1);
tlo frustum;
