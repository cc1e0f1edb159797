# skidflow_blocks: the primitive block types, their builder interface and registry.
skidflow_layer(skidflow_blocks
  SOURCES
    block.cpp
    registry.cpp
    block_docs.cpp
    table_data.cpp
    function.cpp
    switching_expression.cpp
    sources/constant.cpp
    sources/clock.cpp
    sources/step.cpp
    sources/ramp.cpp
    continuous/integrator.cpp
    continuous/limited_integrator.cpp
    continuous/lag.cpp
    nonlinear/limiter.cpp
    nonlinear/dead_zone.cpp
    nonlinear/relay.cpp
    nonlinear/switch.cpp
    tables/lookup_1d.cpp
    tables/lookup_2d.cpp
  DEPENDS skidflow_expr)
