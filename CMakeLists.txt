cmake_minimum_required(VERSION 3.25)
project(skidflow VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# All from Debian 12's packages (see README.md): no download at build time.
find_package(Boost 1.74 REQUIRED)           # libboost-graph-dev (header-only part)
find_package(nlohmann_json 3.11 REQUIRED)   # nlohmann-json3-dev
find_package(CLI11 REQUIRED)                # libcli11-dev
find_package(Catch2 2.13 REQUIRED)          # catch2
find_package(Eigen3 3.4 REQUIRED NO_MODULE)  # libeigen3-dev
find_package(SUNDIALS 6 REQUIRED)          # libsundials-dev: CVODE for stiff models

set(SKIDFLOW_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wno-restrict)  # GCC 12 reports std::string concatenation falsely (GCC bug 105329)

# The blocks' numerical kernels, embedded as text in every natively compiled model.
file(READ blocks/kernels.h SKIDFLOW_KERNELS)
configure_file(engine/native_kernels_text.cpp.in generated/native_kernels_text.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS blocks/kernels.h)

add_library(skidflow_engine STATIC
  engine/error.cpp
  engine/units.cpp
  engine/json_file.cpp
  engine/expression_functions.cpp
  engine/expression_parser.cpp
  engine/expression_tree.cpp
  engine/expression_dimension.cpp
  engine/expression_program.cpp
  engine/diagram.cpp
  engine/case.cpp
  engine/signal_table.cpp
  engine/instance_scope.cpp
  engine/linker.cpp
  engine/model.cpp
  engine/scheduler.cpp
  engine/stepper.cpp
  engine/rk4.cpp
  engine/dopri5.cpp
  engine/cvode_stepper.cpp
  engine/small_lu_solver.cpp
  engine/compiled_sundials_kernels.cpp
  engine/simulation.cpp
  engine/trim.cpp
  engine/metrics.cpp
  engine/output_files.cpp
  engine/summary.cpp
  engine/dot_export.cpp
  engine/native_code.cpp
  engine/native_model.cpp
  engine/jacobian_pattern.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/native_kernels_text.cpp
  blocks/block.cpp
  blocks/registry.cpp
  blocks/table_data.cpp
  blocks/constant.cpp
  blocks/clock.cpp
  blocks/function.cpp
  blocks/integrator.cpp
  blocks/limited_integrator.cpp
  blocks/lag.cpp
  blocks/lookup_1d.cpp
  blocks/lookup_2d.cpp
  blocks/limiter.cpp
  blocks/dead_zone.cpp
  blocks/relay.cpp
  blocks/switch.cpp
  blocks/step.cpp
  blocks/ramp.cpp
)
target_include_directories(skidflow_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skidflow_engine PUBLIC nlohmann_json::nlohmann_json Boost::boost Eigen3::Eigen
  SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared
  SUNDIALS::sunlinsolklu_shared SUNDIALS::sunmatrixsparse_shared)
target_compile_options(skidflow_engine PRIVATE ${SKIDFLOW_WARNINGS})
# The compiler that builds skidflow also compiles models for native evaluation.
set_source_files_properties(engine/native_model.cpp PROPERTIES
  COMPILE_DEFINITIONS "SKIDFLOW_CXX_COMPILER=\"${CMAKE_CXX_COMPILER}\"")
target_link_libraries(skidflow_engine PUBLIC ${CMAKE_DL_LIBS})

add_executable(diagram_run tools/diagram_run.cpp)
target_link_libraries(diagram_run PRIVATE skidflow_engine CLI11::CLI11)
target_compile_options(diagram_run PRIVATE ${SKIDFLOW_WARNINGS})

add_executable(diagram_dot tools/diagram_dot.cpp)
target_link_libraries(diagram_dot PRIVATE skidflow_engine CLI11::CLI11)
target_compile_options(diagram_dot PRIVATE ${SKIDFLOW_WARNINGS})


# Benchmarks (Google Benchmark, libbenchmark-dev): speed is measured here, never in tests.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_blocks tools/bench/block_eval_bench.cpp)
  target_link_libraries(bench_blocks PRIVATE skidflow_engine benchmark::benchmark)
endif()

add_library(skidflow_twin STATIC tools/bench/twin_brake_line.cpp)
target_link_libraries(skidflow_twin PUBLIC skidflow_engine)
if(benchmark_FOUND)
  add_executable(bench_engine tools/bench/engine_vs_twin_bench.cpp)
  target_link_libraries(bench_engine PRIVATE skidflow_twin benchmark::benchmark)
  target_compile_definitions(bench_engine PRIVATE SKIDFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(bench_linear tools/bench/linear_solver_bench.cpp)
  target_link_libraries(bench_linear PRIVATE skidflow_engine benchmark::benchmark)
  target_compile_definitions(bench_linear PRIVATE SKIDFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
