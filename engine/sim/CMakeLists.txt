periskin_add_layer(sim
  SOURCES control_trace.cpp object_movers.cpp probes.cpp realtime.cpp scene.cpp scene_check.cpp skin_pps.cpp toml_reader.cpp view_builder.cpp
          world.cpp robot_ports.cpp robot_link.cpp log_replay.cpp robot_outputs.cpp
  DEPS control physics perception pps skin robot net core
  PRIVATE_LIBS tomlplusplus::tomlplusplus)
