# issue 20: the Netgen manual's degenerated edge: a sphere of radius 0.5 on
# the end of a cylinder of radius 0.5, tangent to it along the circle
# x = 1. No edge is found on that circle (cylinder and sphere have colinear
# normals all along it, the plane x = 1 is no face there), so the
# cylinder's face has no boundary at x = 1 and its front runs on along the
# infinite cylinder; it stopped at 10^6 triangles after minutes, now at 10
# times the size field's estimate with the place.
algebraic3d
solid cyl = cylinder(0,0,0; 1,0,0; 0.5) and plane(0,0,0; -1,0,0) and plane(1,0,0; 1,0,0);
solid main = cyl or sphere(1,0,0; 0.5);
tlo main;
