# One GoogleTest program per tests/<area>/*_test.cpp (areas core, quadric, graph, plan, report mirror the
# source tree; cli runs the regrasp binary), each registered with CTest under two labels: its area and its
# kind, one of
#   unit      fast and in-process: `ctest -L unit` is the quick check (under a minute on two cores);
#   property  randomised or many-object properties, in-process;
#   cli       runs the regrasp binary;
#   slow      a program with a case above about 10 s (measured), whatever it is otherwise.
# Support headers are under tests/support/, input corpora under tests/data/ (reached through
# REGRASP_SOURCE_DIR, the project root).
include(GoogleTest)

# Kinds by measurement (a full `ctest -j2` on two shared cores, 2026-12-19: seconds per program, the
# longest case in brackets); every other program of tests/ is unit (cli for tests/cli), all under 10 s.
set(regrasp_property_tests
  algebraic_decision_test        # 13 (5): agreement with sampling and faceted LPs on random hulls
  faceted_builder_sandwich_test  # 58 (9): inner ⊆ exact ⊆ outer on bundled objects and 50 random hulls
  plan_search_test)              # 21 (8): random reachable pairs on every bundled object
set(regrasp_slow_tests
  exact_builder_exact_only_test  # 204 (36): both decision modes on every bundled object
  cell_geometry_test             # 84 (19)
  graph_command_exact_test       # 44 (26), runs the binary
  faceted_builder_test           # 26 (22)
  combos_test                    # 19 (11): range tree against brute force on hundreds of random sets
  exact_builder_test)            # 14 (11): sampling ⊆ exact on 106 hulls

file(GLOB_RECURSE _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${_tests})
  get_filename_component(stem ${src} NAME_WE)
  get_filename_component(area ${src} DIRECTORY)
  get_filename_component(area ${area} NAME)
  if(area STREQUAL "tests")
    message(WARNING "tests/${stem}.cpp is outside the area folders: its area label is 'tests'")
  endif()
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
  if(area STREQUAL "cli")
    add_dependencies(${stem} regrasp)  # only tests/cli runs the binary (tests/support/run_command.h)
  endif()
  gtest_discover_tests(${stem} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  # The labels are set on the discovered cases afterwards (gtest_discover_tests lists them in ${stem}_TESTS):
  # its PROPERTIES flattens a list value, so LABELS "area;kind" would not survive it.
  set(_labels ${CMAKE_CURRENT_BINARY_DIR}/${stem}_labels.cmake)
  file(WRITE ${_labels} "foreach(t IN LISTS ${stem}_TESTS)\n"
    "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${area};${kind}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_labels})
endforeach()
