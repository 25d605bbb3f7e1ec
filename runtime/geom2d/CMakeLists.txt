mesher_add_stage(geom2d DEPS geom LIBS Eigen3::Eigen)
