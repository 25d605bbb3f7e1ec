mesher_add_stage(improve DEPS mesh geom check front2d LIBS Eigen3::Eigen)
