# extrusion (path; profile; d) along a closed path in no plane: four
# circular arcs (3-point splines of equal legs) through (+-1.5, +-1.5, 0),
# their control points alternately 1 below and above z = 0 (a saddle),
# G1 at the joints, each arc in a plane tilted its own way. With d = z the
# profile's y axis tilts with the tangent, its x axis turns about it. The
# profile: an L (a square of side 0.6 about the path less its quadrant
# u, v > 0; area 0.27, first moments Mu = Mv = -0.0135), not convex: the
# formula over its sides' half planes, each side swept along the path.
# The volume is the integral of the tube map's Jacobian 1 - u kX - v kY,
# A L - Mu int kX - Mv int kY = 0.27 L + 0.0135 (int kX + int kY), with
# L = 4 R theta = 13.687661 (R = 1.951331, theta = 1.753631) and, by
# quadrature, int kX = -6.052783, int kY = 0 (the saddle's symmetry):
# 3.613956.
algebraic3d
curve2d ell = (6; -0.3, -0.3; -0.3, 0.3; 0, 0.3; 0, 0; 0.3, 0; 0.3, -0.3;
  6; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 5; 2, 5, 6; 2, 6, 1);
curve3d loop = (8; 1.5, 1.5, 0; 0, 3, -1; -1.5, 1.5, 0; -3, 0, 1; -1.5, -1.5, 0; 0, -3, -1; 1.5, -1.5, 0; 3, 0, 1;
  4; 3, 1, 2, 3; 3, 3, 4, 5; 3, 5, 6, 7; 3, 7, 8, 1);
solid saddle = extrusion (loop; ell; 0, 0, 1);
tlo saddle;
