# The periskin executable: GUI, CLI sub-commands, headless runner.
#
# Sub-commands register themselves (app/command.h): every app/*.cpp is part of
# the program. The code shared with the tests (panels, frame, headless
# renderer, argument parser) is the periskin_app library, so the screenshot
# tests draw the UI exactly as the app does.
file(GLOB PERISKIN_APP_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(periskin_app STATIC ${PERISKIN_APP_LIB_SOURCES})
target_include_directories(periskin_app PUBLIC ${PROJECT_SOURCE_DIR})
# OpenCV's videoio records the window (ui/video_recorder.h): the host encodes video.
target_link_libraries(periskin_app PUBLIC periskin_engine PkgConfig::IMGUI glfw OpenGL::OpenGL
                      PRIVATE periskin_warnings opencv_videoio opencv_core)
target_include_directories(periskin_app SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

file(GLOB PERISKIN_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(periskin ${PERISKIN_APP_SOURCES})
target_link_libraries(periskin PRIVATE periskin_app periskin_warnings)
install(TARGETS periskin RUNTIME DESTINATION bin)
