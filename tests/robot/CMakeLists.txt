periskin_add_test(robot_test
  SOURCES dh_chain_test.cpp robot_model_test.cpp icub_body_test.cpp
  LIBS periskin_robot)
