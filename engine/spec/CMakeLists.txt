# skidflow_spec: the input files: diagrams, cases, metric specs.
skidflow_layer(skidflow_spec
  SOURCES
    diagram.cpp
    metric_spec.cpp
    case.cpp
    run_options.cpp
  DEPENDS skidflow_expr skidflow_solvers)
