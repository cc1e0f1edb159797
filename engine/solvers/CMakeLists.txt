# skidflow_solvers: ODE steppers (rk4, dopri5, CVODE) and the solver registry.
skidflow_layer(skidflow_solvers
  SOURCES
    registry.cpp
    rk4.cpp
    dopri5.cpp
    event_locator.cpp
    cvode/cvode_stepper.cpp
    cvode/small_lu_solver.cpp
    cvode/compiled_sundials_kernels.cpp
  DEPENDS skidflow_core SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsolklu_shared
    SUNDIALS::sunmatrixsparse_shared)
