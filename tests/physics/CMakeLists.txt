# physics_world_test drives the whole Bullet world with the procedural iCub and skin;
# bullet_shapes_test checks the private Bullet shape builder, so it needs Bullet too.
periskin_add_test(physics_test
  SOURCES physics_params_test.cpp physics_object_test.cpp contact_patch_test.cpp
          bullet_shapes_test.cpp physics_world_test.cpp
  LIBS periskin_physics periskin_skin periskin_robot PkgConfig::BULLET)
