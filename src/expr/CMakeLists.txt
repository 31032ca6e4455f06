# The expression compiler: one file per phase (see include/seiche/expr/compiler.hpp).
add_library(seiche_expr
  lexer.cpp
  ast.cpp
  parser.cpp
  sema.cpp
  tensor_types.cpp
  operators.cpp
  code_builder.cpp
  fold.cpp
  fragment.cpp
  lowering.cpp
  named_expressions.cpp
  wall_images.cpp
  previous_values.cpp
  lowering_algebra.cpp
  tensor_ops.cpp
  schedule.cpp
  compiler.cpp
  plan.cpp
  plan_describe.cpp
)
target_include_directories(seiche_expr PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(seiche_expr PUBLIC seiche_core seiche_particles)
