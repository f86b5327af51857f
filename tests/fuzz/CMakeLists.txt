# The fuzz campaign over the files Periskin reads (tests/fuzz/fuzz_inputs.py): a CI-sized
# run here, at most 60 s; `fuzz_inputs.py --long` is the long one (README: Tests).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME fuzz_inputs
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_inputs.py
                   --periskin $<TARGET_FILE:periskin> --source ${PROJECT_SOURCE_DIR} --budget 45)
  # A screenshot case renders headless (EGL).
  set_tests_properties(fuzz_inputs PROPERTIES TIMEOUT 90 LABELS "fuzz;gl")
endif()
