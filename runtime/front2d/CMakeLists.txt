mesher_add_stage(front2d DEPS rules geom mesh check LIBS mesher_rules_generated Eigen3::Eigen)
