include(Catch)

add_library(skidflow_test_main STATIC test_main.cpp test_support.cpp)
target_link_libraries(skidflow_test_main PUBLIC skidflow_engine Catch2::Catch2 Eigen3::Eigen)
target_compile_definitions(skidflow_test_main PUBLIC
  SKIDFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKIDFLOW_DIAGRAM_RUN="$<TARGET_FILE:diagram_run>"
  SKIDFLOW_DIAGRAM_DOT="$<TARGET_FILE:diagram_dot>"
  SKIDFLOW_DIAGRAM_LINEARIZE="$<TARGET_FILE:diagram_linearize>")
# The study command's tests (and, where MPI is found, its MPI build's).
set_property(SOURCE study/diagram_study_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  SKIDFLOW_DIAGRAM_STUDY="$<TARGET_FILE:diagram_study>")
if(TARGET diagram_study_mpi)
  set_property(SOURCE study/diagram_study_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    SKIDFLOW_DIAGRAM_STUDY_MPI="$<TARGET_FILE:diagram_study_mpi>")
endif()

add_executable(skidflow_tests
  core/units_test.cpp
  core/did_you_mean_test.cpp
  expr/expression_test.cpp
  expr/dimension_test.cpp
  expr/compile_test.cpp
  model/scheduler_test.cpp
  solvers/solver_test.cpp
  solvers/registry_test.cpp
  solvers/cvode_errors_test.cpp
  solvers/cvode_statistics_test.cpp
  solvers/cvode_roots_test.cpp
  spec/bad_input_test.cpp
  spec/hostile_input_test.cpp
  spec/case_test.cpp
  spec/run_options_test.cpp
  spec/loader_test.cpp
  spec/loader_cache_test.cpp
  spec/composite_test.cpp
  spec/parameter_choices_test.cpp
  spec/set_argument_test.cpp
  diagrams/repository_test.cpp
  run/trim_metrics_test.cpp
  run/failure_messages_test.cpp
  run/crossing_time_test.cpp
  run/mode_settling_test.cpp
  run/native_test.cpp
  run/linearize_test.cpp
  run/linear_response_test.cpp
  run/bandwidth_test.cpp
  model/jacobian_pattern_test.cpp
  model/run_state_test.cpp
  model/model_blueprint_test.cpp
  run/parallel_runs_test.cpp
  run/run_parameters_test.cpp
  run/run_monitor_test.cpp
  run/state_tolerances_test.cpp
  solvers/sundials_kernels_test.cpp
  solvers/small_lu_test.cpp
  diagrams/brake_test.cpp
  diagrams/hydraulics_test.cpp
  diagrams/flywheel_test.cpp
  diagrams/antiskid_test.cpp
  diagrams/control_notch_test.cpp
  diagrams/module_modes_test.cpp
  cases/f111_flywheel_test.cpp
  cases/f111_3dof_test.cpp
  cases/f111_6dof_test.cpp
  diagrams/gear_walk_test.cpp
  diagrams/gear_torsion_test.cpp
  diagrams/airplane_3dof_test.cpp
  blocks/sources_test.cpp
  blocks/function_test.cpp
  blocks/integrators_test.cpp
  blocks/limit_location_test.cpp
  blocks/optional_bounds_test.cpp
  blocks/block_docs_test.cpp
  blocks/lookup_test.cpp
  blocks/nonlinear_test.cpp
  blocks/switching_test.cpp
  blocks/switching_location_test.cpp
  tools/cli_test.cpp
  tools/diagram_dot_test.cpp
  tools/diagram_linearize_test.cpp
  tools/hostile_cli_test.cpp
  tools/twin_test.cpp
  tools/record_units_test.cpp
  tools/run_progress_test.cpp
  study/sampling_test.cpp
  study/study_spec_test.cpp
  study/study_inputs_test.cpp
  study/diagram_study_test.cpp
)
target_link_libraries(skidflow_tests PRIVATE skidflow_test_main skidflow_twin)
skidflow_precompile(skidflow_tests ${SKIDFLOW_PCH_LAYERS} <catch2/catch.hpp>)
add_dependencies(skidflow_tests diagram_run diagram_dot diagram_linearize diagram_study)
if(TARGET diagram_study_mpi)
  add_dependencies(skidflow_tests diagram_study_mpi)
endif()
# Natively compiled models are cached inside the build tree, not in the user's cache.
# A test that hangs fails on the time limit instead of holding the suite (the slowest takes
# about 15 s here). Instrumented (the sanitize preset) the F-111 runs are far slower: on a
# machine loaded about fivefold the two-thread F-111 test reached 300 s and the modulated dry
# and wet stops took 292 s, so that preset allows 900 s. --warn NoTests: a ctest entry whose
# name selects no Catch test fails instead of passing empty (a ';' in a test's name splits it
# into two CMake arguments).
set(SKIDFLOW_TEST_TIMEOUT 300 CACHE STRING "the time limit of each test, in seconds")
catch_discover_tests(skidflow_tests EXTRA_ARGS --warn NoTests
                     PROPERTIES ENVIRONMENT "SKIDFLOW_CACHE_DIR=${CMAKE_BINARY_DIR}/native_cache"
                     TIMEOUT ${SKIDFLOW_TEST_TIMEOUT})

# The layering: no include points up the layers (tools/check_layers.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME "no include points up the layers" COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR})

# The README's "Write your first diagram" walk-through, run as written (tools/readme_walkthrough.py).
add_test(NAME "the README's first-diagram walk-through runs as written and gives its stated output"
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/readme_walkthrough.py ${PROJECT_SOURCE_DIR}/README.md ${CMAKE_BINARY_DIR})
set_tests_properties("the README's first-diagram walk-through runs as written and gives its stated output"
                     PROPERTIES ENVIRONMENT "SKIDFLOW_CACHE_DIR=${CMAKE_BINARY_DIR}/native_cache" TIMEOUT 300)

# The plot scripts: units read from the CSV header, the runway's static mu-slip curve (issue 22).
add_test(NAME "the plot scripts convert from the CSV header's units and draw the static mu-slip curve"
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/plot_scripts_test.py ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties("the plot scripts convert from the CSV header's units and draw the static mu-slip curve"
                     PROPERTIES ENVIRONMENT "SKIDFLOW_CACHE_DIR=${CMAKE_BINARY_DIR}/native_cache" TIMEOUT 300)
# The JSON Schemas of the input files: generated, checked in, and every input file validates (issue 22).
add_test(NAME "python: the JSON Schemas are generated and every input file validates"
         COMMAND /usr/bin/python3 -B ${PROJECT_SOURCE_DIR}/tests/tools/schema_test.py ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
# tools/plot_study.py: one colour per line value across the panels, one legend, PNG and SVG.
add_test(NAME "python: tools/plot_study.py colours and legend"
         COMMAND Python3::Interpreter -B -m unittest -v plot_study_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tools)
