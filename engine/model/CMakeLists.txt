# skidflow_model: the linked model: linker, instance scopes, scheduler, Jacobian pattern.
skidflow_layer(skidflow_model
  SOURCES
    signal_table.cpp
    instance_scope.cpp
    linker.cpp
    model.cpp
    scheduler.cpp
    jacobian_pattern.cpp
  DEPENDS skidflow_blocks skidflow_spec Boost::boost)
