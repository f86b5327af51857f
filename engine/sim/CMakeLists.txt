periskin_add_layer(sim
  SOURCES believed_body.cpp bullet_body.cpp control_trace.cpp eye_view.cpp lesson.cpp lesson_check.cpp
          object_movers.cpp probes.cpp realtime.cpp scene.cpp scene_check.cpp scene_shapes.cpp skin_pps.cpp
          tick.cpp toml_reader.cpp view_builder.cpp view_ghosts.cpp world.cpp world_events.cpp world_model.cpp world_state.cpp
          robot_ports.cpp robot_link.cpp log_replay.cpp robot_outputs.cpp robot_source.cpp robot_session.cpp
  DEPS control physics perception pps skin robot net core
  PRIVATE_LIBS tomlplusplus::tomlplusplus)
