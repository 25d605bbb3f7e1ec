# A half spherical shell 0.1 thick (radii 3.4 and 3.3), cut through its
# centre: at h 0.267799 the fronts on the two spheres meet along circles
# of latitude and leave holes of no width (face_mesher.cpp sliver_at_base).
algebraic3d
solid m = sphere (0, 0, 0; 3.4) and not sphere (0, 0, 0; 3.3) and plane (0, 0, 0; 0, 0, 1);
tlo m;
