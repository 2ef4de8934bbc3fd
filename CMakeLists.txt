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
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Boost REQUIRED COMPONENTS graph)
find_package(TBB REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# One interface target carries the exact-arithmetic stack, so no target can miss MPFI.
add_library(regrasp_exact INTERFACE)
target_link_libraries(regrasp_exact INTERFACE CGAL::CGAL ${MPFI_LIBRARIES} gmpxx gmp mpfr)
target_include_directories(regrasp_exact SYSTEM INTERFACE ${MPFI_INCLUDE_DIR})
target_compile_definitions(regrasp_exact INTERFACE CGAL_USE_MPFI)
target_compile_options(regrasp_exact INTERFACE -Wall -Wextra)

# A module is a static library of every .cpp in its folder.
function(regrasp_module name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()

regrasp_module(regrasp_core core regrasp_exact TBB::tbb Eigen3::Eigen)
file(GLOB _quadric_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/quadric/*.cpp)
file(GLOB _graph_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/graph/*.cpp)
set(regrasp_libraries regrasp_core)
if(_quadric_sources)
  regrasp_module(regrasp_quadric quadric regrasp_core)
  list(PREPEND regrasp_libraries regrasp_quadric)
endif()
if(_graph_sources)
  regrasp_module(regrasp_graph graph ${regrasp_libraries} nlohmann_json::nlohmann_json Boost::graph)
  list(PREPEND regrasp_libraries regrasp_graph)
endif()

# The command-line tool: every file of apps/regrasp/ is one part of it.
file(GLOB _regrasp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/regrasp/*.cpp)
add_executable(regrasp ${_regrasp_sources})
target_link_libraries(regrasp PRIVATE ${regrasp_libraries} CLI11::CLI11 nlohmann_json::nlohmann_json)

# Tools (object generator, ...) and benchmarks: one program per file.
file(GLOB _tools CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/tools/*.cpp)
foreach(src ${_tools})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE ${regrasp_libraries} CLI11::CLI11 nlohmann_json::nlohmann_json)
endforeach()
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/bench/*.cpp)
foreach(src ${_benches})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE ${regrasp_libraries} benchmark::benchmark)
  target_compile_definitions(${stem} PRIVATE REGRASP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()

# Tests: one GoogleTest program per tests/*_test.cpp, all registered with CTest.
enable_testing()
include(GoogleTest)
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
foreach(src ${_tests})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE ${regrasp_libraries} GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(${stem} PRIVATE
    REGRASP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    REGRASP_BINARY="$<TARGET_FILE:regrasp>")
  add_dependencies(${stem} regrasp)
  gtest_discover_tests(${stem} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()
