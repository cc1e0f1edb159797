# skidflow_expr: the expression language: parser, tree, dimensions, instruction list, C++ writer.
skidflow_layer(skidflow_expr
  SOURCES
    expression_functions.cpp
    expression_parser.cpp
    expression_tree.cpp
    expression_dimension.cpp
    expression_program.cpp
    compile.cpp
    code_writer.cpp
  DEPENDS skidflow_core)
