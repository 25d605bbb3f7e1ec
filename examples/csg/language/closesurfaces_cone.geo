# identify closesurfaces between two coaxial cones of one half-angle (45
# degrees): a lampshade 0.05 thick. The inner cone has its apex at z = -1
# (radius 1 at z = 0), the outer one is its offset by 0.05 along the
# normal, the same cone with its apex 0.05 sqrt(2) lower (radius 1 +
# 0.05 sqrt(2) at z = 0). Each prism stands on a triangle of the inner
# cone, its top the point of the outer cone on the inner one's normal
# through each corner (Netgen's close-surface map), 0.05 away. The two
# rims are cones about the axis normal to the shade (apexes at z = 1 and
# z = 3, opening downwards), which hold those normal lines: strips of
# quads. In u = rho - z, v = rho + z the shade is 1 < u < 1 + a, 1 < v < 3
# (a = 0.05 sqrt(2)); volume pi a (3 + a / 2) = 0.67429.
algebraic3d
solid inner = cone (0, 0, 0; 1; 0, 0, 1; 2);
solid outer = cone (0, 0, 0; 1.0707106781186548; 0, 0, 1; 2.0707106781186548);
solid low = cone (0, 0, 0; 1; 0, 0, -1; 2);
solid high = cone (0, 0, 1; 2; 0, 0, 0; 3);
solid shade = outer and not inner and not low and high;
identify closesurfaces inner outer;
tlo shade;
