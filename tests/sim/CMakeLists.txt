periskin_add_test(sim_test
  SOURCES scene_test.cpp scene_check_test.cpp toml_reader_test.cpp lesson_test.cpp world_test.cpp view_builder_test.cpp scenario_test.cpp skin_pps_test.cpp realtime_test.cpp
          tick_test.cpp object_movers_test.cpp probes_test.cpp control_trace_test.cpp
          believed_body_test.cpp world_model_test.cpp
          robot_ports_test.cpp robot_link_test.cpp log_replay_test.cpp robot_outputs_test.cpp robot_source_test.cpp
          surface_distance_test.cpp perception_mode_test.cpp view_ghosts_test.cpp
  LIBS periskin_sim periskin_trace_replay)

# The demo scenes' acceptance sessions (a few seconds each): label `scenario`.
periskin_add_test(sim_scenario_test
  SOURCES control_scenario_test.cpp
  LIBS periskin_sim
  LABELS scenario)
