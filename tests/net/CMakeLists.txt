# YARP peers for tests: the traces' parser and in-process peer, and a fake iCub.
add_library(periskin_trace_replay STATIC trace_replay.cpp fake_icub.cpp)
target_link_libraries(periskin_trace_replay PUBLIC periskin_net periskin_core GTest::gtest PRIVATE periskin_warnings)
target_include_directories(periskin_trace_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

periskin_add_test(net_test
  SOURCES
    bottle_test.cpp
    bottle_text_test.cpp
    wire_test.cpp
    socket_test.cpp
    name_client_test.cpp
    name_server_test.cpp
    connection_test.cpp
    inbound_connections_test.cpp
    port_test.cpp
    remote_reader_test.cpp
    dumper_log_test.cpp
    log_playback_test.cpp
    trace_replay_test.cpp
    loopback_test.cpp
  LIBS periskin_net periskin_trace_replay)

# ---- libFuzzer over the decoders (clang's -fsanitize=fuzzer; Debian: clang, libclang-rt-14-dev) --
# Built with clang next to the GCC build; the CTest test runs it for a few seconds from the
# committed corpus, and is skipped (with the reason) where clang's fuzzer runtime is missing.
# A longer run: tests/net/fuzz/README.md.
set(net_fuzz_sources
  ${PROJECT_SOURCE_DIR}/tests/net/fuzz/net_decoders_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/engine/net/bottle.cpp
  ${PROJECT_SOURCE_DIR}/engine/net/bottle_text.cpp
  ${PROJECT_SOURCE_DIR}/engine/net/wire.cpp
  ${PROJECT_SOURCE_DIR}/engine/net/dumper_log.cpp
  ${PROJECT_SOURCE_DIR}/engine/core/error.cpp
  ${PROJECT_SOURCE_DIR}/engine/core/file_io.cpp)
find_program(PERISKIN_CLANGXX NAMES clang++ clang++-14)
set(net_fuzz_ok FALSE)
if(PERISKIN_CLANGXX)
  set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe)
  file(MAKE_DIRECTORY ${probe_dir})
  file(WRITE ${probe_dir}/probe.cpp
       "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(COMMAND ${PERISKIN_CLANGXX} -fsanitize=fuzzer probe.cpp -o probe
                  WORKING_DIRECTORY ${probe_dir} RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
  if(probe_result EQUAL 0)
    set(net_fuzz_ok TRUE)
  endif()
endif()
set(net_fuzz_bin ${CMAKE_CURRENT_BINARY_DIR}/net_decoders_fuzz)
set(net_fuzz_corpus ${PROJECT_SOURCE_DIR}/tests/net/fuzz/corpus)
if(net_fuzz_ok)
  add_custom_command(OUTPUT ${net_fuzz_bin}
    COMMAND ${PERISKIN_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR}/engine ${net_fuzz_sources} -o ${net_fuzz_bin}
    DEPENDS ${net_fuzz_sources}
    COMMENT "libFuzzer target net_decoders_fuzz (clang)")
  add_custom_target(net_decoders_fuzz ALL DEPENDS ${net_fuzz_bin})
  add_test(NAME net_decoders_fuzz COMMAND ${PROJECT_SOURCE_DIR}/tests/net/fuzz/run.sh ${net_fuzz_bin} ${net_fuzz_corpus} 5)
  set_tests_properties(net_decoders_fuzz PROPERTIES LABELS fuzz TIMEOUT 120)
else()
  add_test(NAME net_decoders_fuzz COMMAND sh -c
           "echo 'net_decoders_fuzz skipped: clang with its libFuzzer runtime is missing (Debian: clang libclang-rt-14-dev, see scripts/install-deps)'; exit 77")
  set_tests_properties(net_decoders_fuzz PROPERTIES SKIP_RETURN_CODE 77 LABELS fuzz)
endif()
