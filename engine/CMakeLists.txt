# libperiskin_engine: everything that is not GUI.
#
# Each layer is its own static library so that the dependency directions of
# ARCHITECTURE.md are enforced by the linker, not only by review:
#   sim -> {control, perception, pps, physics, skin, robot, net} -> core ;  render -> sim(SceneView), core
# periskin_engine is the union of all of them.

# periskin_add_layer(<name> SOURCES ... [DEPS ...] [PUBLIC_LIBS ...])
# Creates periskin_<name>, with engine/ as the include root ("core/error.h").
function(periskin_add_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(periskin_${name} STATIC ${L_SOURCES})
  target_include_directories(periskin_${name} PUBLIC ${PROJECT_SOURCE_DIR}/engine)
  target_link_libraries(periskin_${name} PRIVATE periskin_warnings ${L_PRIVATE_LIBS})
  foreach(dep IN LISTS L_DEPS)
    target_link_libraries(periskin_${name} PUBLIC periskin_${dep})
  endforeach()
  if(L_PUBLIC_LIBS)
    target_link_libraries(periskin_${name} PUBLIC ${L_PUBLIC_LIBS})
  endif()
  set_property(GLOBAL APPEND PROPERTY PERISKIN_LAYERS periskin_${name})
endfunction()

# Order matters: a layer's dependencies are added before it.
foreach(layer core plot robot skin pps physics perception control net sim render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

add_library(periskin_engine INTERFACE)
get_property(layers GLOBAL PROPERTY PERISKIN_LAYERS)
target_link_libraries(periskin_engine INTERFACE ${layers})
