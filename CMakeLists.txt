cmake_minimum_required(VERSION 3.13)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
if(NOT DEAL_II_WITH_MPI OR NOT DEAL_II_WITH_P4EST)
  message(FATAL_ERROR "spall needs deal.II configured with MPI and p4est")
endif()
# Release unless asked otherwise: deal.II's initialisation would pick its Debug build
# (assertions everywhere, many times slower) for a bare `cmake ..`.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
deal_ii_initialize_cached_variables()

project(spall VERSION 0.1.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

configure_file(include/spall/base/version.h.in
               ${CMAKE_BINARY_DIR}/include/spall/base/version.h)

file(GLOB_RECURSE SPALL_SOURCES CONFIGURE_DEPENDS source/*.cc)
list(FILTER SPALL_SOURCES EXCLUDE REGEX "source/app/")
add_library(spall_lib STATIC ${SPALL_SOURCES})
target_include_directories(spall_lib PUBLIC include ${CMAKE_BINARY_DIR}/include)
target_compile_definitions(spall_lib PRIVATE SPALL_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
deal_ii_setup_target(spall_lib)
# The element-by-element FE kernel is compute bound: let the compiler unroll and vectorise it.
set_source_files_properties(source/fem/shared_cell_matrices.cc PROPERTIES COMPILE_OPTIONS "-O3")
# The DEM link batches likewise; without FMA contraction, so that they give the per-link
# code's forces bit for bit; without errno and traps, which change no result but let square
# roots and the branches of the law (as selects) vectorise.
set_source_files_properties(source/dem/cohesive_link_batches.cc PROPERTIES
                            COMPILE_OPTIONS "-O3;-ffp-contract=off;-fno-math-errno;-fno-trapping-math")

add_executable(spall source/app/main.cc source/app/command_help.cc)
target_link_libraries(spall spall_lib)
deal_ii_setup_target(spall)

enable_testing()
add_subdirectory(tests)

# Benchmarks (bench/): built with the rest, run by hand; figures in doc/performance.md.
add_executable(fem_operator_bench bench/fem/operator_throughput.cc)
target_link_libraries(fem_operator_bench spall_lib)
deal_ii_setup_target(fem_operator_bench)
find_package(benchmark REQUIRED)
add_executable(dem_link_kernel_bench bench/dem/link_kernel.cc)
target_link_libraries(dem_link_kernel_bench spall_lib benchmark::benchmark)
deal_ii_setup_target(dem_link_kernel_bench)
add_executable(exact_sum_bench bench/base/exact_sum.cc)
target_link_libraries(exact_sum_bench spall_lib benchmark::benchmark)
deal_ii_setup_target(exact_sum_bench)
