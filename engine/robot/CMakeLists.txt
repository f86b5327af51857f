periskin_add_layer(robot
  SOURCES dh_chain.cpp robot_model.cpp icub_body.cpp
  DEPS core)
