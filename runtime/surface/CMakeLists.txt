mesher_add_stage(surface DEPS csg edges size3d front2d rules geom mesh check improve LIBS mesher_rules_generated Eigen3::Eigen)
