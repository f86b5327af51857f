# Google Benchmark programs are added by each layer's bench file.

# ---- robot: forward kinematics of all chains, one arm Jacobian (tests/bench/robot_bench.cpp)
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark REQUIRED)
endif()
add_executable(robot_bench robot_bench.cpp)
target_link_libraries(robot_bench PRIVATE periskin_robot benchmark::benchmark periskin_warnings)
