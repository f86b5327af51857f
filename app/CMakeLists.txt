# The periskin executable: GUI, CLI sub-commands, headless runner.
#
# Sub-commands register themselves (app/command.h); every .cpp here is part of
# the program. Code shared with the tests (panels, headless frame loop) lives
# in periskin_app so that screenshot tests can draw the UI exactly as the app does.
file(GLOB PERISKIN_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PERISKIN_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_executable(periskin main.cpp ${PERISKIN_APP_SOURCES})
target_include_directories(periskin PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(periskin PRIVATE periskin_engine periskin_warnings)
install(TARGETS periskin RUNTIME DESTINATION bin)
