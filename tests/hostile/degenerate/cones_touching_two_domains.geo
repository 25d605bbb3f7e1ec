algebraic3d
# the double cone of half angle 30 degrees (tip at z = 1) as two tlos: the cone below the tip (z >= 0) and the one above it (z <= 2) touch at the tip; each domain's boundary is manifold, they share the apex as a vertex
solid lower = cone(0, 0, 0; 0.57735; 0, 0, 1; 0) and plane(0, 0, 0; 0, 0, -1) and plane(0, 0, 1; 0, 0, 1);
solid upper = cone(0, 0, 0; 0.57735; 0, 0, 1; 0) and plane(0, 0, 1; 0, 0, -1) and plane(0, 0, 2; 0, 0, 1);
tlo lower;
tlo upper;
