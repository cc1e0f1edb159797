# skidflow_run: running a model: simulation, trim, metrics, native evaluation.

# The blocks' numerical kernels, embedded as text in every natively compiled model.
file(READ ${PROJECT_SOURCE_DIR}/engine/core/kernels.h SKIDFLOW_KERNELS)
configure_file(native_kernels_text.cpp.in native_kernels_text.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/core/kernels.h)
skidflow_layer(skidflow_run
  SOURCES
    simulation.cpp
    mode_settling.cpp
    trim.cpp
    metrics.cpp
    native_evaluation.cpp
    linearize.cpp
    modal_analysis.cpp
    balance.cpp
    linear_response.cpp
    hold_states.cpp
    bandwidth.cpp
    run_limits.cpp
    recorded_units.cpp
    state_tolerances.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/native_kernels_text.cpp
  DEPENDS skidflow_model skidflow_solvers Eigen3::Eigen ${CMAKE_DL_LIBS})
# The compiler that builds skidflow also compiles models for native evaluation.
set_source_files_properties(native_evaluation.cpp PROPERTIES
  COMPILE_DEFINITIONS "SKIDFLOW_CXX_COMPILER=\"${CMAKE_CXX_COMPILER}\"")
