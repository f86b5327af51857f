# control: avoidance / reaching from the peripersonal-space activations (paper II-D) and gaze.
# Knows the robot model (DH chains, Jacobians, limits) and nothing of skin files, Bullet, GL or ImGui.
periskin_add_layer(control
  SOURCES taxel_vote.cpp point_velocity_ik.cpp avoid_reach_controller.cpp gaze_controller.cpp
  DEPS robot core)
