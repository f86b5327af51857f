# Google Benchmark programs: speed is measured here, never asserted in the unit
# tests. Each program prints its figures; the issue notes report them (as ratios
# against a reference run in the same binary where an issue asks for one).
find_package(benchmark REQUIRED)

# periskin_add_bench(<name> LIBS ...): tests/bench/<name>.cpp
function(periskin_add_bench name)
  cmake_parse_arguments(B "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark periskin_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/icub.h
endfunction()

# robot: forward kinematics of all chains, one arm Jacobian
periskin_add_bench(robot_bench LIBS periskin_robot)

# render: one headless frame at 1280x720 and 640x480 (hand-built scenes and the procedural iCub)
periskin_add_bench(render_bench LIBS periskin_render periskin_render_test_scenes periskin_robot periskin_skin)
target_compile_definitions(render_bench PRIVATE PERISKIN_BENCH_ICUB)

# pps: activation evaluations, fast against the original code's method; learning update
periskin_add_bench(pps_bench LIBS periskin_pps)

# physics: real-time factor of the Bullet world with the full body and 1, 10, 50 objects
# thrown, carried (approach) or resting
periskin_add_bench(physics_bench LIBS periskin_physics periskin_skin periskin_robot)

# sim: real-time factor of the whole World::step with 1, 10, 50 objects
periskin_add_bench(sim_bench LIBS periskin_sim)

# control: one avoidance/reaching update (vote + DLS), the vote, one DLS solve, one gaze
# update and one fixation solve
periskin_add_bench(control_bench LIBS periskin_control)

# app: frame times at 1280x720 (default scene, GUI learning scene, panels, the avoidance demo)
periskin_add_bench(gui_bench LIBS periskin_app)

# net: decoding 384-double skin frames (frame decoder + fast path) against a memcpy of the same bytes
periskin_add_bench(net_bench LIBS periskin_net)

# perception: the stereo pipeline per pair of eye images on one core, the optical flow alone,
# the rendering of an eye pair, and a fixed OpenCV reference to quote them against
periskin_add_bench(perception_bench LIBS periskin_eye_rig opencv_core opencv_imgproc)
target_include_directories(perception_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# eyes: the real-time factor of stereo-learn-left-forearm (eye pairs rendered headless, the
# pipeline on them) against the same scene with the oracle
periskin_add_bench(eyes_bench LIBS periskin_app)
