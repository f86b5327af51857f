# Bullet stays private: only engine/physics includes it (double precision, bullet-float64).
periskin_add_layer(physics
  SOURCES physics_params.cpp physics_object.cpp contact_patch.cpp bullet_shapes.cpp
          physics_world.cpp
  DEPS skin robot core
  PRIVATE_LIBS PkgConfig::BULLET)
