mesher_add_stage(io DEPS mesh)
