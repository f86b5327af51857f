periskin_add_test(sim_test
  SOURCES scene_test.cpp world_test.cpp view_builder_test.cpp scenario_test.cpp skin_pps_test.cpp realtime_test.cpp control_scenario_test.cpp
          surface_distance_test.cpp
  LIBS periskin_sim)
