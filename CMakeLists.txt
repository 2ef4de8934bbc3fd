cmake_minimum_required(VERSION 3.20)
project(regrasp LANGUAGES CXX)

# Exact regrasp planning on switching graphs (see README.md and papers/).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(CGAL REQUIRED)
find_package(MPFI REQUIRED)        # CGAL's FindMPFI: the algebraic kernels need it (shared/STACK.md)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Boost REQUIRED)       # header-only parts: Boost.Graph's adjacency_list and searches, disjoint sets
find_package(TBB REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# One interface target carries the exact-arithmetic stack, so no target can miss MPFI.
add_library(regrasp_exact INTERFACE)
target_link_libraries(regrasp_exact INTERFACE CGAL::CGAL ${MPFI_LIBRARIES} gmpxx gmp mpfr)
target_include_directories(regrasp_exact SYSTEM INTERFACE ${MPFI_INCLUDE_DIR})
target_compile_definitions(regrasp_exact INTERFACE CGAL_USE_MPFI)

# Warnings for the project's own code only (not propagated to consumers of the libraries).
add_library(regrasp_warnings INTERFACE)
target_compile_options(regrasp_warnings INTERFACE -Wall -Wextra)

# A module is a static library of the .cpp files of its folder (and, with RECURSE, of its subfolders);
# what it links says which modules it may use, so the link graph enforces the layering.
function(regrasp_module name)
  cmake_parse_arguments(arg "RECURSE" "DIR" "SOURCES;LINKS" ${ARGN})
  set(sources ${arg_SOURCES})
  if(arg_DIR)
    if(arg_RECURSE)
      file(GLOB_RECURSE globbed CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${arg_DIR}/*.cpp)
    else()
      file(GLOB globbed CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${arg_DIR}/*.cpp)
    endif()
    list(APPEND sources ${globbed})
  endif()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${arg_LINKS} PRIVATE regrasp_warnings)
endfunction()

# core -> quadric -> graph (model, builders) -> check | plan | report -> apps. The graph model (the data
# and its JSON) is its own library so that the checker can use it without linking any decider.
regrasp_module(regrasp_core DIR core LINKS regrasp_exact TBB::tbb Boost::headers)
regrasp_module(regrasp_quadric DIR quadric RECURSE LINKS regrasp_core)
regrasp_module(regrasp_graph_model
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/graph/switching_graph.cpp ${CMAKE_CURRENT_SOURCE_DIR}/graph/graph_json.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/graph/json_reader.cpp
  LINKS regrasp_core nlohmann_json::nlohmann_json)
file(GLOB _graph_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/graph/*.cpp)
list(REMOVE_ITEM _graph_sources ${CMAKE_CURRENT_SOURCE_DIR}/graph/switching_graph.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/graph/graph_json.cpp ${CMAKE_CURRENT_SOURCE_DIR}/graph/json_reader.cpp)
regrasp_module(regrasp_graph SOURCES ${_graph_sources} LINKS regrasp_graph_model regrasp_quadric)
regrasp_module(regrasp_check DIR graph/check LINKS regrasp_graph_model)
regrasp_module(regrasp_plan DIR graph/plan LINKS regrasp_graph regrasp_quadric nlohmann_json::nlohmann_json)
regrasp_module(regrasp_report DIR graph/report LINKS regrasp_graph)
set(regrasp_libraries regrasp_report regrasp_plan regrasp_check regrasp_graph regrasp_graph_model regrasp_quadric
  regrasp_core)

# The command-line tool: every file of apps/regrasp/ is one part of it.
file(GLOB _regrasp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/regrasp/*.cpp)
add_executable(regrasp ${_regrasp_sources})
target_link_libraries(regrasp PRIVATE ${regrasp_libraries} CLI11::CLI11 nlohmann_json::nlohmann_json regrasp_warnings)

# Tools (object generator, ...) and benchmarks: one program per file.
file(GLOB _tools CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/tools/*.cpp)
foreach(src ${_tools})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE ${regrasp_libraries} CLI11::CLI11 nlohmann_json::nlohmann_json regrasp_warnings)
endforeach()
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/bench/*.cpp)
foreach(src ${_benches})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE ${regrasp_libraries} benchmark::benchmark regrasp_warnings)
  target_compile_definitions(${stem} PRIVATE REGRASP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()

# Tests: tests/CMakeLists.txt (one GoogleTest program per tests/<area>/*_test.cpp, labelled for ctest -L).
enable_testing()
add_subdirectory(tests)
