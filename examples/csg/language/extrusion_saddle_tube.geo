# A circle profile (four exact quarter-circle splines of radius 0.3 about
# the path) along the closed saddle loop of extrusion_saddle.geo (four
# circular arcs in tilted planes, d = z): all four segments lie on one
# circle, so the sweep is one closed surface without edges (a bent tube),
# meshed from a seed as the torus primitive is. Centred on the path, its
# volume is A L = 0.09 pi L, L = 4 R theta = 13.687661: 3.870095.
algebraic3d
curve2d circle = (8; 0.3, 0; 0.3, 0.3; 0, 0.3; -0.3, 0.3; -0.3, 0; -0.3, -0.3; 0, -0.3; 0.3, -0.3;
  4; 3, 1, 2, 3; 3, 3, 4, 5; 3, 5, 6, 7; 3, 7, 8, 1);
curve3d loop = (8; 1.5, 1.5, 0; 0, 3, -1; -1.5, 1.5, 0; -3, 0, 1; -1.5, -1.5, 0; 0, -3, -1; 1.5, -1.5, 0; 3, 0, 1;
  4; 3, 1, 2, 3; 3, 3, 4, 5; 3, 5, 6, 7; 3, 7, 8, 1);
solid bent = extrusion (loop; circle; 0, 0, 1);
tlo bent;
