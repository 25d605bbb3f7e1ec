mesher_add_stage(size3d DEPS csg edges LIBS Eigen3::Eigen)
