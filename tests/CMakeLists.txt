# One GoogleTest program per tests/<area>/*_test.cpp (areas core, quadric, graph, plan, report mirror the
# source tree; cli runs the regrasp binary), each registered with CTest under two labels: its area and its
# kind, one of
#   unit      fast and in-process: `ctest -L unit` is the quick check (under a minute on two cores);
#   property  randomised or many-object properties, in-process;
#   cli       runs the regrasp binary;
#   slow      any program above about 10 s (measured; a slow one keeps its area label only besides).
# Support headers are under tests/support/, input corpora under tests/data/ (reached through
# REGRASP_SOURCE_DIR, the project root).
include(GoogleTest)

set(regrasp_property_tests)
set(regrasp_slow_tests)

file(GLOB_RECURSE _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${_tests})
  get_filename_component(stem ${src} NAME_WE)
  get_filename_component(area ${src} DIRECTORY)
  get_filename_component(area ${area} NAME)
  if(stem IN_LIST regrasp_slow_tests)
    set(kind slow)
  elseif(area STREQUAL "cli")
    set(kind cli)
  elseif(stem IN_LIST regrasp_property_tests)
    set(kind property)
  else()
    set(kind unit)
  endif()
  add_executable(${stem} ${src})
  set_target_properties(${stem} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})  # build/<name>_test, as before
  target_link_libraries(${stem} PRIVATE ${regrasp_libraries} GTest::gtest_main nlohmann_json::nlohmann_json
    regrasp_warnings)
  target_compile_definitions(${stem} PRIVATE
    REGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    REGRASP_BINARY="$<TARGET_FILE:regrasp>")
  # Only a program that runs the binary (through tests/support/run_command.h) waits for it to be built.
  file(STRINGS ${src} _runs REGEX "run_regrasp\\(")
  if(_runs)
    add_dependencies(${stem} regrasp)
  endif()
  gtest_discover_tests(${stem} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 900 LABELS "${area};${kind}")
endforeach()
