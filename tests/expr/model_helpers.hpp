#pragma once
/// \file
/// \brief Small builders of Models for the compiler's tests: a 2D case with scalar fields and one
/// group of equations given as "field = expression" or "d(field)/dt = expression" lines.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "seiche/core/model.hpp"
#include "seiche/expr/compiler.hpp"

namespace seiche::test {

inline Model make_model(const std::vector<std::string>& scalars, const std::vector<std::string>& vectors = {},
                        int dimension = 2) {
  Model model;
  model.name = "test";
  model.file = "test.xml";
  model.dimension = dimension;
  for (const auto& name : scalars) model.fields.push_back({name, FieldType::Scalar, {}});
  for (const auto& name : vectors) model.fields.push_back({name, FieldType::Vector, {}});
  ParticleSet set;
  set.name = "water";
  model.particle_sets.push_back(set);
  model.parameters.push_back(constant_parameter("g", 9.81, "9.81"));
  return model;
}

/// "f = expr" or "d(f)/dt = expr", at line `line` of test.xml.
inline Equation make_equation(const std::string& text, int line = 10) {
  Equation equation;
  const std::size_t equals = text.find(" = ");
  std::string left = text.substr(0, equals);
  if (left.rfind("d(", 0) == 0) {
    equation.is_rate = true;
    left = left.substr(2, left.find(')') - 2);
  }
  equation.field = left;
  equation.expression = {text.substr(equals + 3), {"test.xml", line, 5}};
  equation.where = {"test.xml", line, 1};
  return equation;
}

inline EquationGroup make_group(const std::vector<std::string>& equations, const std::string& name = "step") {
  EquationGroup group;
  group.name = name;
  int line = 10;
  for (const auto& text : equations) group.equations.push_back(make_equation(text, line++));
  return group;
}

/// Adds a group "step" with the one equation `q = expression` (the expression from column 1 of
/// line 10 of test.xml); returns the group.
inline EquationGroup& add_single_equation_group(Model& model, const std::string& expression) {
  EquationGroup group;
  group.name = "step";
  Equation equation;
  equation.field = "q";
  equation.expression = {expression, {"test.xml", 10, 1}};
  equation.where = {"test.xml", 10, 1};
  group.equations.push_back(equation);
  model.groups.push_back(group);
  return model.groups.back();
}

/// Compiles `model` and expects exactly one error: `message`, at line 10 of test.xml and
/// `column` (`expression` names the case in failure messages).
inline void expect_the_single_error(const Model& model, const std::string& expression, const std::string& message,
                                    int column) {
  DiagnosticSink diagnostics;
  EXPECT_FALSE(expr::compile_model(model, diagnostics)) << expression;
  ASSERT_GE(diagnostics.error_count(), 1) << expression;
  const Diagnostic& first = diagnostics.all()[0];
  EXPECT_EQ(first.message, message) << expression;
  EXPECT_EQ(first.where.line, 10) << expression;
  EXPECT_EQ(first.where.column, column) << expression << ": " << format(first);
  EXPECT_EQ(first.where.file, "test.xml");
  EXPECT_EQ(diagnostics.error_count(), 1) << expression << "\n" << diagnostics.format_all();
}

/// Compiles `model` with one group `q = expression` and expects exactly one error: `message`,
/// at line 10 and `column`.
inline void expect_single_error(Model model, const std::string& expression, const std::string& message, int column) {
  add_single_equation_group(model, expression);
  expect_the_single_error(model, expression, message, column);
}

/// Counts stages of `kind` in `program`.
inline int count_stages(const plan::Program& program, plan::Stage::Kind kind) {
  int count = 0;
  for (const auto& stage : program.stages) count += stage.kind == kind;
  return count;
}

/// Counts instructions with `op` in `stage`.
inline int count_ops(const plan::Stage& stage, plan::OpCode op) {
  int count = 0;
  for (const auto& in : stage.code) count += in.op == op;
  return count;
}

}  // namespace seiche::test
