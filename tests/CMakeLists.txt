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
  set(props "")
  if(T_LABELS)
    set(props PROPERTIES LABELS "${T_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} ${props})
endfunction()

add_subdirectory(support)

foreach(layer core plot robot skin pps physics perception control net sim render app layering fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

if(PERISKIN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
