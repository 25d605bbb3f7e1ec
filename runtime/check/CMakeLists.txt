mesher_add_stage(check DEPS mesh geom)
