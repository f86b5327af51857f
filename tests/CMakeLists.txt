# GoogleTest suites mirror engine/: tests/pps/representation_test.cpp goes with
# engine/pps/representation.cpp. Tests that need a GL context carry the label
# "gl" (and their names end in GLTest), so `ctest -L gl` / `ctest -LE gl` pick them.
find_package(GTest REQUIRED)
include(GoogleTest)

# periskin_add_test(<name> SOURCES ... [LIBS ...] [LABELS ...])
# One executable per suite; each TEST becomes a CTest test.
function(periskin_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} periskin_test_support GTest::gtest_main periskin_warnings)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # Labels are set by a CTest include file of our own that runs after the discovery: a list passed
  # through gtest_discover_tests(PROPERTIES LABELS "a;b") is flattened on its way into the generated
  # script and keeps only "a". The discovery leaves every test's name in ${name}_TESTS.
  if(T_LABELS)
    set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
    file(WRITE "${labels_file}"
         "if(${name}_TESTS)\n"
         "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\n"
         "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
  endif()
endfunction()

# Tests that need a real window run under `xvfb-run -a`, which takes the first free display from 99
# up. Two build trees testing at once (two checkouts on one machine) could both find the same display
# free and one fails to start its server; each build tree starts its search at its own number.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  string(MD5 build_dir_hash "${CMAKE_BINARY_DIR}")
  string(SUBSTRING "${build_dir_hash}" 0 3 build_dir_hash)
  math(EXPR PERISKIN_XVFB_SERVER_NUM "100 + 0x${build_dir_hash} % 800")
  set(PERISKIN_XVFB_RUN "${XVFB_RUN} -n ${PERISKIN_XVFB_SERVER_NUM}")
  # Xvfb resets when its last client leaves; a test that closes a window and opens the next one can
  # reach the server while it resets ("Failed to open display"). -noreset keeps it up.
  set(PERISKIN_XVFB_SERVER_ARGS "-screen 0 1280x1024x24 -noreset")
endif()

add_subdirectory(support)

foreach(layer core plot robot skin pps physics perception control net sim render app layering fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

if(PERISKIN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
