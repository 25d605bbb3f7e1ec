mesher_add_stage(mesh LIBS Eigen3::Eigen)
