mesher_add_stage(front3d DEPS rules geom mesh check LIBS mesher_rules_generated)
