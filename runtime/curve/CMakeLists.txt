mesher_add_stage(curve DEPS mesh csg edges surface geom2d LIBS Eigen3::Eigen)
