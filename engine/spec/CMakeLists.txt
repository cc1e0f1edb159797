# skidflow_spec: the input files: diagrams, cases, metric specs, composites; the loader reads them all.
skidflow_layer(skidflow_spec
  SOURCES
    diagram.cpp
    file_keys.cpp
    metric_spec.cpp
    case.cpp
    run_options.cpp
    case_inheritance.cpp
    composite.cpp
    loader.cpp
    loader_cache.cpp
  DEPENDS skidflow_expr skidflow_solvers)
