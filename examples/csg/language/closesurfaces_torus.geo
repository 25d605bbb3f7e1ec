# identify closesurfaces between two tori of one core circle (centre 0,
# axis z, major radius 2) with minor radii 0.5 and 0.55: the upper half
# of a tube's wall 0.05 thick (cut by the plane z = 0 of the core circle).
# Each prism stands on a triangle of the inner torus, its top the radial
# image about the core circle (the point of the outer torus on the inner
# one's normal: Netgen's close-surface map). The two flat annuli at z = 0
# hold those normal lines: strips of quads. Volume (Pappus): half of
# 2 pi R * pi (0.55^2 - 0.5^2) = 2 pi^2 (0.0525) = 1.03631.
algebraic3d
solid inner = torus (0, 0, 0; 0, 0, 1; 2; 0.5);
solid outer = torus (0, 0, 0; 0, 0, 1; 2; 0.55);
solid half = outer and not inner and plane (0, 0, 0; 0, 0, -1);
identify closesurfaces inner outer;
tlo half;
