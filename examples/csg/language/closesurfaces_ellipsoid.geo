# identify closesurfaces between two ellipsoids: the upper half of a shell
# between the semi-axes (1, 0.8, 0.6) and (1.05, 0.85, 0.65), cut by the
# plane z = 0 of their common axes. The two have no common normals, so the
# layer's thickness varies; each prism stands on a triangle of the inner
# ellipsoid, its top the point of the outer one on the inner one's normal
# through each corner (Netgen's close-surface map; a quadratic along the
# line). The plane z = 0 holds the normals of the inner ellipsoid's points
# on it: a strip of quads. Volume: 2/3 pi (1.05 0.85 0.65 - 1 0.8 0.6) =
# 0.20970.
algebraic3d
solid inner = ellipsoid (0, 0, 0; 1, 0, 0; 0, 0.8, 0; 0, 0, 0.6);
solid outer = ellipsoid (0, 0, 0; 1.05, 0, 0; 0, 0.85, 0; 0, 0, 0.65);
solid half = outer and not inner and plane (0, 0, 0; 0, 0, -1);
identify closesurfaces inner outer;
tlo half;
