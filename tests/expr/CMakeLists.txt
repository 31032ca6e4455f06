# The expression compiler's tests. Suites are named for what they test: Lexer, Parser, Sema,
# BadExpression, Plan, Sum, Grad, Div, Laplace, Reduction (test_expr), TensorOps, TensorErrors
# (test_expr_tensor) and MuparserOracle
# (test_expr_oracle: Seiche's bytecode backend against muparser 2.3.3).
seiche_add_test(test_expr
  SOURCES lexer_test.cpp parser_test.cpp sema_test.cpp bad_expression_test.cpp plan_test.cpp
  LIBS seiche_expr)
target_include_directories(test_expr PRIVATE ${PROJECT_SOURCE_DIR}/src/expr)

seiche_add_test(test_expr_oracle
  SOURCES muparser_oracle_test.cpp
  LIBS seiche_expr seiche_exec muparser::muparser)

seiche_add_test(test_expr_operators
  SOURCES sum_test.cpp grad_test.cpp div_test.cpp laplace_test.cpp reduction_test.cpp
  LIBS seiche_expr seiche_exec)

seiche_add_test(test_expr_image_previous
  SOURCES image_previous_errors_test.cpp
  LIBS seiche_expr seiche_case)
target_include_directories(test_expr_image_previous PRIVATE ${PROJECT_SOURCE_DIR}/src/expr)

# TensorOps (the tensor algebra against Eigen) and TensorErrors (its type errors).
seiche_add_test(test_expr_tensor
  SOURCES tensor_ops_test.cpp tensor_errors_test.cpp
  LIBS seiche_expr seiche_exec Eigen3::Eigen)
