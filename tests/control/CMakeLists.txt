periskin_add_test(control_test
  SOURCES taxel_vote_test.cpp point_velocity_ik_test.cpp avoid_reach_controller_test.cpp
          gaze_controller_test.cpp
  LIBS periskin_control)
