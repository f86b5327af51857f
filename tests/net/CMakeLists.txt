# The YARP traces as test vectors: parser and in-process peer (tests only).
add_library(periskin_trace_replay STATIC trace_replay.cpp)
target_link_libraries(periskin_trace_replay PUBLIC periskin_net GTest::gtest PRIVATE periskin_warnings)

periskin_add_test(net_test
  SOURCES
    bottle_test.cpp
    bottle_text_test.cpp
    wire_test.cpp
    socket_test.cpp
    name_client_test.cpp
    name_server_test.cpp
    connection_test.cpp
    port_test.cpp
    remote_reader_test.cpp
    dumper_log_test.cpp
    trace_replay_test.cpp
    loopback_test.cpp
  LIBS periskin_net periskin_trace_replay)
