#pragma once
/// \file
/// \brief The execution plan: what the compiler (expr/) hands to the executor (exec/).
///
/// Everything here is scalar: the compiler scalarises vectors (a 2D vector field is two component
/// arrays, a vector expression two scalar code sequences), folds parameters and constants, removes
/// repeated subexpressions and drops what nothing needs. A Program is a list of stages separated by
/// barriers; a stage is one loop over particles (Pointwise), one fused pass over the neighbour list
/// (Pair), or one global reduction. Code is register bytecode: each instruction reads registers and
/// writes one; the executor runs each instruction as a tight loop over a block of particles (or of
/// pairs), so no per-node dispatch happens per particle.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "seiche/core/model.hpp"
#include "seiche/particles/kernel.hpp"

namespace seiche::plan {

enum class OpCode : std::uint8_t {
  // --- loads (into register dst) ---
  Constant,      ///< dst = value
  LoadField,     ///< dst = field[component] at the particle (pair stages: at i)
  LoadFieldJ,    ///< dst = field[component] at the neighbour j (pair stages only)
  LoadId,        ///< dst = stable particle id (as a double)
  LoadScalar,    ///< dst = scalars[slot] (t, dt, reduction results)
  // --- kernel (pair stages only): a = distance register, b = support radius register ---
  KernelValue,           ///< dst = W(r, R) of `kernel`
  KernelGradientFactor,  ///< dst = (1/r) dW/dr of `kernel`: grad_i W = factor * (x_i - x_j)
  // --- arithmetic and muparser's functions (dst = f(a[, b[, c]])) ---
  Add, Subtract, Multiply, Divide, Power, Negate,
  Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual, And, Or,
  Select,  ///< dst = a != 0 ? b : c
  Minimum, Maximum,  ///< two-argument; variadic min/max are chains
  Abs, Sign, Rint /* floor(a + 0.5), as muparser */, Sqrt, Exp, Log, Log2, Log10,
  Sin, Cos, Tan, Asin, Acos, Atan, Sinh, Cosh, Tanh, Asinh, Acosh, Atanh, Atan2,
  /// dst = minmod(a, b): the argument of smaller magnitude when both have the same sign, else 0
  /// (van Leer 1979 slope limiter; non-finite arguments give NaN). Not a muparser function.
  Minmod,
  /// dst = the data function Plan::data_functions[slot] of one, two or three scalar operands
  /// (a[, b[, c]]): a raster sampled at (a, b), say. NaN where the function has no value; the
  /// executor then stops the run with the function's reason (DataFunctionFailure).
  Data1, Data2, Data3,
};

/// Number of register operands (a, b, c) an opcode reads.
int operand_count(OpCode op);
const char* opcode_name(OpCode op);

struct Instruction {
  OpCode op = OpCode::Constant;
  std::uint16_t dst = 0, a = 0, b = 0, c = 0;
  double value = 0.0;     ///< Constant
  int field = -1;         ///< LoadField / LoadFieldJ: index into Plan::fields
  int component = 0;      ///< LoadField / LoadFieldJ
  int slot = -1;          ///< LoadScalar; Data1-3: index into Plan::data_functions
  KernelId kernel = KernelId::WendlandC2;  ///< KernelValue / KernelGradientFactor
};

/// Where a stage's result goes: register `reg` into field[component] (fresh arrays, swapped in
/// after the stage) or into a scalar slot (reductions).
struct Store {
  std::uint16_t reg = 0;
  int field = -1;
  int component = 0;
};

enum class ReductionKind { Minimum, Maximum, Sum, Mean };

struct Stage {
  /// Scalar: `code` runs once (one lane, no particle: only Constant, LoadScalar and arithmetic)
  /// and register `reduction_register` is stored into scalar `reduction_slot` (e.g. the time
  /// step `cfl * min_all(...)` after the reduction that feeds it).
  enum class Kind { Pointwise, Pair, Reduction, Scalar };
  Kind kind = Kind::Pointwise;
  int set = 0;  ///< the particles i the stage loops over (a set of the model)
  /// Pointwise / Reduction: per-particle code. Pair: per-pair code (reads i and j).
  std::vector<Instruction> code;
  int register_count = 0;
  /// Pointwise: stores into fields. Pair: each store's register is summed over the neighbours j
  /// of i, in list order, and the sum stored into the field at i (the fused pass of every `sum`
  /// of the stage). Reduction: unused.
  std::vector<Store> stores;
  /// Pair: the support-radius field whose neighbour list the pass needs, and the fields read at
  /// j (the executor refreshes them in ghost particles before the pass).
  int radius_field = -1;
  std::vector<std::pair<int, int>> fields_read_at_j;  ///< (field, component)
  /// Reduction: register reduced over the set's particles into scalar `reduction_slot`.
  /// Scalar: register evaluated once into `reduction_slot`.
  ReductionKind reduction = ReductionKind::Sum;
  std::uint16_t reduction_register = 0;
  int reduction_slot = -1;
  /// For `seiche check`: which equations (and which operators) this stage computes.
  std::string description;
};

/// A sequence of stages run in order; a barrier separates consecutive stages.
struct Program {
  std::vector<Stage> stages;
  /// When the program computes a scalar (time step, convergence test, diagnostics column):
  /// the slot holding it after the last stage, else -1.
  int result_slot = -1;
  bool empty() const { return stages.empty(); }
};

/// The Role::WallImage fields, by name: what the ghost code records about each ghost's image
/// (GhostBoundary::ImageFields; 0 at real particles), read at j by the pair terms image_j,
/// image_offset_j and own_image_ij. The names are no identifiers, so no case field has them.
inline constexpr const char* kImageReflectedField = "image:reflected";
inline constexpr const char* kImageOffsetField = "image:offset";
inline constexpr const char* kImageSourceIdField = "image:source_id";

struct PlanField {
  std::string name;
  FieldType type = FieldType::Scalar;
  enum class Role { Position, Declared, Rate, Temporary, WallImage } role = Role::Declared;
  bool written_to_output = false;
  int rate_of = -1;  ///< Role::Rate: the field it is d/dt of
};

/// One group of equations, compiled.
struct GroupPlan {
  std::string name;
  int set = 0;
  Program body;           ///< one iteration: assignments and rate evaluations
  Program until;          ///< empty when the group runs once; result_slot holds the test
  int max_iterations = 1;
  std::vector<std::pair<int, int>> rates;  ///< (field, its rate field) advanced by the integrator
};

/// A data function the plan calls (Data1-3), with where the case declared it.
struct PlanDataFunction {
  std::string name;
  std::shared_ptr<const DataFunction> function;
  SourceLocation where;
};

struct Plan {
  int dimension = 2;
  std::vector<PlanDataFunction> data_functions;  ///< the model's, in order
  std::vector<PlanField> fields;    ///< fields[0] is the position x
  std::vector<std::string> scalars; ///< scalar slots; "t" is 0 and "dt" is 1
  /// Per particle set (index = set): a Region shape's test, a pointwise program over candidate
  /// lattice points storing 1 (inside) or 0 into field `region_field`; empty for other shapes.
  std::vector<Program> region_tests;
  int region_field = -1;
  std::vector<GroupPlan> initial;   ///< per-set initial values, then the case's initial groups
  std::vector<GroupPlan> groups;    ///< every step, in order
  Program time_step;                ///< result_slot: the step the case asks for
  Program output_only;              ///< fields needed only for output: run on output steps
  std::vector<std::pair<std::string, Program>> diagnostics;  ///< extra diagnostics.csv columns
  std::vector<std::string> skipped; ///< "equation for 'q' (line 40): nothing reads it", ...
  int find_field(const std::string& name) const;
  /// The human-readable plan `seiche check` prints.
  std::string describe() const;
};

/// Every program of the plan: region tests, the initial and step groups' bodies and tests, the
/// time step, the output-only fields and the diagnostics.
std::vector<const Program*> plan_programs(const Plan& plan);

constexpr int kTimeSlot = 0;
constexpr int kTimeStepSlot = 1;

}  // namespace seiche::plan
