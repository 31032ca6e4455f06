#pragma once
/// \file
/// \brief The writer of a pair stage's C++ function (native_source.hpp), shared by its three
/// files: native_source.cpp (tracing the prepared code, the pair loop and its kernels),
/// native_source_hoist.cpp (values of the neighbour alone, computed once per particle) and
/// native_source_guard.cpp (summands computed only where their guard holds).
///
/// The prepared code reuses registers; the writer gives every value it computes a name of its own
/// (v<k> for the k-th instruction), so the function is straight-line code the C++ compiler keeps in
/// registers. The code is cut into segments at each called kernel (one without its shape's text;
/// the others are written inline); a value read in a later segment than its own, a called
/// kernel's distance and per-pair radius, and every stored value are also written to an array of
/// the chunk's lanes (A<k>), which the later code reads.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "native_operations.hpp"
#include "native_source.hpp"
#include "prepared_code.hpp"
#include "seiche/expr/plan.hpp"
#include "seiche/particles/kernel.hpp"

namespace seiche::exec::native_pair {

using plan::OpCode;

/// Lanes of one inner loop: a particle's neighbours are taken this many at a time.
constexpr int kChunkLanes = 64;

/// A value of the generated code.
struct Value {
  std::string name;    ///< its C++ variable (or expression: a field at i, a uniform)
  int segment = -1;    ///< the segment that computes it; -1: known before any (i or uniform)
  bool array = false;  ///< also kept in the array A<name> over the chunk's lanes
  bool of_i = false;   ///< a field at i or the id of i (segment -1, not a uniform)
};

/// One operand as the generated code reads it.
struct Operand {
  int value = -1;    ///< index into the values, or -1 for a field read at j
  std::string text;  ///< the field read at j (f<slot>[j])
  int slot = -1;     ///< the field read at j: its binding slot
};

/// One emitted instruction of the prepared code.
struct Step {
  std::size_t code_index = 0;
  int segment = 0;
  std::vector<Operand> operands;
  std::vector<int> outputs;  ///< values it writes (the pair distance writes its components too)
};

class PairSourceWriter {
 public:
  PairSourceWriter(const PreparedCode& prepared, int dimension, NativeBindings& bindings)
      : prepared_(prepared), dimension_(dimension), bindings_(bindings),
        register_value_(static_cast<std::size_t>(prepared.register_count), -1) {}

  std::optional<std::string> write(const std::string& function_name);

 private:
  void bind_uniform(std::uint16_t reg);

  int add_value(std::string name, int segment);

  int field_slot(int field, int component);

  /// The field at i: a per-particle constant fi<slot>.
  int field_at_i(int field, int component);

  Operand operand(std::size_t k, int o);

  /// Records instruction k: its operands' values and the values it writes.
  bool trace(std::size_t k);

  /// A kernel reads its distance from an array, its radius from an array or a per-particle value.
  bool mark_kernel_inputs(const Step& step);

  std::string read(const Operand& operand, int segment) const;

  bool is_kernel_output(int value) const { return kernel_outputs_.count(value) > 0; }

  std::string function_text(const std::string& function_name);

  /// A kernel whose shape has its source text (SEICHE_KERNEL_SHAPE) is written into the code.
  static bool inlined(KernelId kernel);

  bool is_kernel_op(const Step& step) const;

  /// A kernel called through its batch function: the end of a segment.
  bool is_called_kernel(const Step& step) const;

  std::string shape_namespace(KernelId kernel) const;

  /// The namespaces holding the inlined kernels' shapes, before the function.
  void write_shapes(std::ostringstream& out) const;

  /// What an inlined kernel needs of a radius at i, once per particle: 1/R and the factor of R
  /// alone, in the order of the batch loop over one radius (kernel_definition.hpp).
  void write_kernel_prologues(std::ostringstream& out) const;

  /// C_D R^-D (value) or 4 C_D R^-(D+2) (gradient factor), from 1/R.
  std::string kernel_factor(const plan::Instruction& in, const std::string& inverse) const;

  /// An inlined kernel op in its segment's loop: f(q) at q = 2 r / R, times the factor of R.
  void write_inlined_kernel(const Step& step, std::ostringstream& body) const;

  void write_kernel_pointers(std::ostringstream& out);

  void write_segments(std::ostringstream& out);

  /// The C++ expression of a load at j or an operation step, each operand as `text_of` gives it
  /// (the pair loop reads a value of an earlier segment from its array; the hoist, by name).
  template <class TextOf>
  std::string expression(const Step& step, const TextOf& text_of) const {
    const plan::Instruction& in = prepared_.block_code[step.code_index];
    if (in.op == OpCode::LoadFieldJ)
      return numbered("f", static_cast<std::size_t>(load_slot(in))) + "[j]";
    std::vector<std::string> texts;
    for (const Operand& used : step.operands) texts.push_back(text_of(used));
    return *operation_text(in.op, texts);
  }

  /// One instruction in its segment's loop; true when it reads a field at j. A value of j alone
  /// that is hoisted is read from its array; one needed only by hoisted values is not written.
  bool write_step(const Step& step, std::ostringstream& body);

  // Values of the neighbour alone, computed once per particle (native_source_hoist.cpp).

  static bool is_costly(OpCode op);

  int producer(int value) const { return value >= 0 ? producer_[value] : -1; }

  /// Whether step s (its producers decided) computes a value of j alone.
  bool of_j_alone(std::size_t s) const;

  /// Worth an array: a costly operation, or fields of two or more slots at j (gathers saved).
  bool worth_hoisting(int value) const;

  /// Whether `computed` (steps) hold a costly operation or read fields of two or more slots at j:
  /// worth computing apart (once per particle, or only on the pairs of a guard).
  bool worth_moving(const std::vector<std::size_t>& computed) const;

  int load_slot(const plan::Instruction& in) const { return slots_.at({in.field, in.component}); }

  /// Decides which values of j alone are hoisted (those read by a step that is not, or stored,
  /// and worth it), which steps the pair loop still computes and which the hoist function does.
  void choose_hoisted();

  /// The hoist function (NativePointwiseFunction's signature; `stores` are the hoisted arrays),
  /// or nothing when no value is hoisted.
  std::string hoist_text(const std::string& function_name) const;

  // Summands behind a guard (native_source_guard.cpp).

  /// A condition and the steps its loop computes.
  struct Guard {
    int condition = -1;                ///< the value c, kept in its array
    std::vector<std::size_t> steps;    ///< the steps of its loop, in code order (selects last)
  };

  /// The steps reached from `roots` through what the pair loop computes (a hoisted value is read,
  /// not computed: its operands are not reached).
  std::vector<bool> reached_from(const std::vector<std::size_t>& roots) const;

  /// A step the guarded loop can write: an operation or a load at j (a distance or a kernel
  /// stays in the pair loop).
  bool guardable(std::size_t s) const;

  /// The stored selects of each condition; each becomes a guard when what only its
  /// alternatives need can be moved to the guarded loop and is worth it.
  void choose_guarded();

  void choose_guard(int condition, const std::vector<std::size_t>& selects);

  /// In the pair loop, a guarded step is not written; a guarded select writes its alternative b
  /// (what it is where the guard fails). True when b is read at j.
  bool write_unguarded_alternative(const Step& step, std::ostringstream& body);

  /// Guard g's loop: the lanes where its condition holds, then its steps at those lanes.
  void write_guarded_loop(std::size_t g, std::ostringstream& out) const;

  void write_kernel_call(const Step& step, std::ostringstream& out);

  const PreparedCode& prepared_;
  int dimension_;
  NativeBindings& bindings_;
  std::vector<int> register_value_;  ///< per prepared register: the value it holds now
  std::vector<Value> values_;
  std::vector<Step> steps_;
  std::vector<int> stored_;  ///< the value of each store
  std::map<std::pair<int, int>, int> slots_;
  std::set<int> read_at_i_;
  std::set<int> kernel_outputs_;
  std::map<std::size_t, std::size_t> kernel_slot_;
  std::set<KernelId> inlined_kernels_;
  std::string function_name_;
  std::vector<int> producer_;  ///< per value: the step that computes it, or -1
  std::vector<bool> j_alone_, pair_live_, hoist_live_;  ///< per step
  std::vector<int> hoisted_;             ///< the hoisted values, in order of their arrays
  std::map<int, int> hoisted_slot_;      ///< hoisted value -> its binding slot
  std::vector<Guard> guards_;            ///< the guarded summands' loops
  std::vector<int> guard_of_;            ///< per step: the guard whose loop computes it, or -1
  std::set<std::size_t> guarded_select_;  ///< the stored selects of the guards
  bool uses_id_ = false;
  int segment_ = 0;
};

}  // namespace seiche::exec::native_pair
