mesher_add_stage(rules)
