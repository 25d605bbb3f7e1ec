# As half_shell_thin_centre_cut.geo, cut off-centre and tilted: more than
# half of the shell, the front on each sphere widening past the cut circle.
algebraic3d
solid m = sphere (0, 0, 0; 3.4) and not sphere (0, 0, 0; 3.3) and plane (0, 0, 0.5; 0, 1, 1);
tlo m;
