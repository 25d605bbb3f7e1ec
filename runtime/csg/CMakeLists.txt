mesher_add_stage(csg DEPS geom LIBS Eigen3::Eigen)
mesher_add_grammar(mg_csg csg)
