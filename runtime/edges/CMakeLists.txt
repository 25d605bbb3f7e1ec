mesher_add_stage(edges DEPS csg geom mesh LIBS Eigen3::Eigen)
