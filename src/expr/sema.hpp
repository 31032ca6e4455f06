#pragma once
/// \file
/// \brief Phase 3: the semantic check. Resolves every name (parameters are folded to their
/// values, fields to plan field indices, built-ins x, id, t, dt, _pi, _e), checks types (scalar
/// or vector of the case dimension), subscripts (f_i, f_j and r_ij only inside a pair term;
/// unsubscripted fields not inside one), calls (arity, argument types, keyword arguments) and
/// where each construct may appear. Every error is reported with its position; checking goes on
/// after an error so that one pass reports all of them.
#include <map>
#include <string>
#include <vector>

#include "ast.hpp"
#include "seiche/core/diagnostics.hpp"
#include "seiche/core/model.hpp"

namespace seiche::expr {

/// Where an expression is evaluated.
enum class Context {
  Pointwise,  ///< per particle: equations, initial values, operator arguments, reduction arguments
  PairTerm,   ///< per pair: the term of sum(...)
  Uniform,    ///< once: time step, convergence test, diagnostics (fields only inside reductions)
};

/// Everything names can resolve to, and the neighbour-operator defaults of the case.
struct Symbols {
  int dimension = 2;
  std::map<std::string, double> parameters;
  struct Field {
    std::string name;
    ValueType type = ValueType::Scalar;
  };
  std::vector<Field> fields;  ///< index = plan field index; [0] is x
  KernelId kernel = KernelId::WendlandC2;
  std::string radius_field = "R";
  std::string volume_field = "V";
  std::string pair_radius = "i";
  /// Set while the equations and the <until> of an iterated group are checked: previous(f) is
  /// allowed there (previous_values.hpp).
  bool in_iterated_group = false;
  /// The case's data functions (rasters), called by name: index = Plan::data_functions index.
  struct DataFunctionSymbol {
    std::string name;
    std::vector<DataFunction::Argument> arguments;
    std::string description;  ///< "raster 'bed' (data/bed.tif, band 1)"
  };
  std::vector<DataFunctionSymbol> data_functions;

  int find_field(const std::string& name) const;
  int find_data_function(const std::string& name) const;
};

/// Checks `root` (parsed from `source`) in `context`; annotates it. Returns its type, or Invalid
/// after reporting at least one error.
ValueType check_expression(Node& root, Context context, const Symbols& symbols,
                           const SourceText& source, DiagnosticSink& diagnostics);

/// The pair-radius rules of `pair=` and sph.pair_radius.
const std::vector<std::string>& pair_radius_rules();

}  // namespace seiche::expr
