# Google Benchmark programs are added by each layer's bench file.

# ---- robot: forward kinematics of all chains, one arm Jacobian (tests/bench/robot_bench.cpp)
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark REQUIRED)
endif()
add_executable(robot_bench robot_bench.cpp)
target_link_libraries(robot_bench PRIVATE periskin_robot benchmark::benchmark periskin_warnings)

# ---- render: one headless frame at 1280x720 and 640x480 (tests/bench/render_bench.cpp)
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark REQUIRED)
endif()
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE periskin_render periskin_render_test_scenes benchmark::benchmark
                                           periskin_warnings)
if(TARGET periskin_robot AND TARGET periskin_skin)
  target_link_libraries(render_bench PRIVATE periskin_robot periskin_skin)
  target_compile_definitions(render_bench PRIVATE PERISKIN_BENCH_ICUB)
endif()

# ---- pps: activation evaluations (fast vs the original code's method), learning update (tests/bench/pps_bench.cpp)
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark REQUIRED)
endif()
add_executable(pps_bench pps_bench.cpp)
target_link_libraries(pps_bench PRIVATE periskin_pps benchmark::benchmark periskin_warnings)

# ---- physics: ticks per second (real-time factor) of the Bullet world with the full body and
# 1, 10, 50 objects thrown, carried (approach) or resting (tests/bench/physics_bench.cpp)
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark REQUIRED)
endif()
add_executable(physics_bench physics_bench.cpp)
target_link_libraries(physics_bench PRIVATE periskin_physics periskin_skin periskin_robot
                                            benchmark::benchmark periskin_warnings)

# ---- sim: real-time factor of the whole World::step with 1, 10, 50 objects (tests/bench/sim_bench.cpp)
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE periskin_sim benchmark::benchmark periskin_warnings)

# ---- app: the GUI's frame time at 1280x720 on the GUI learning scene, panels included (tests/bench/gui_bench.cpp)
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark REQUIRED)
endif()
add_executable(gui_bench gui_bench.cpp)
target_link_libraries(gui_bench PRIVATE periskin_app benchmark::benchmark periskin_warnings)

# ---- control: one avoidance/reaching update (vote + DLS), the vote, one DLS solve, one gaze
# update and one fixation solve (tests/bench/control_bench.cpp)
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark REQUIRED)
endif()
add_executable(control_bench control_bench.cpp)
target_link_libraries(control_bench PRIVATE periskin_control benchmark::benchmark periskin_warnings)
