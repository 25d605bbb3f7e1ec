# issue 20: a block with a cylindrical boss 2.8e-3 higher than its top
# face. The boss's side is a strip 2.8e-3 wide: its two circles are close
# edges, which ask for h = 2.8e-3 and grade the top from there (6.4k
# surface triangles at h 0.5, 24k at h 0.25; Netgen 1.7k at h 0.25): within
# the run limit, since the size field's estimate sees the close edges
# (2.6k at h 0.5); a valid mesh.
algebraic3d
solid block = orthobrick(0,0,0; 4,4,1);
solid boss = cylinder(2,2,0; 2,2,1; 1) and plane(0,0,0; 0,0,-1) and plane(0,0,1.0028; 0,0,1);
solid main = block or boss;
tlo main;
