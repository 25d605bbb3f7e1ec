# A sheet ending inside the volume: the disc of radius 0.3 in the plane
# z = 0.5, the part of the plane inside a short cylinder that lies in the
# box. Its free boundary (the circle, where the plane meets the
# cylinder, which bounds no domain) is an edge inside the domain; the tets
# close around the sheet on both sides. Volume 1 (the box's).
algebraic3d
solid box = orthobrick (0, 0, 0; 1, 1, 1);
solid disc_region = cylinder (0.5, 0.5, 0; 0.5, 0.5, 1; 0.3)
    and plane (0, 0, 0.2; 0, 0, -1) and plane (0, 0, 0.8; 0, 0, 1);
solid mid = plane (0, 0, 0.5; 0, 0, 1);
tlo box;
tlo disc_region mid -bc=10 -bcname=disc;
