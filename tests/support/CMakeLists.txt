# Shared test helpers: temporary directories, access to ../shared/data.
add_library(periskin_test_support STATIC test_support.cpp)
target_include_directories(periskin_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(periskin_test_support PUBLIC periskin_core GTest::gtest PRIVATE periskin_warnings)
