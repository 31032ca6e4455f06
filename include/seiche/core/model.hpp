#pragma once
/// \file
/// \brief The Model: everything a case file says, validated and with its parameters evaluated,
/// but with every field expression still as source text (the compiler in expr/ turns those into a
/// Plan). Data flows one way: case/ fills a Model, expr/ compiles it, time/ and io/ run and write it.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "seiche/core/data_function.hpp"
#include "seiche/core/diagnostics.hpp"

namespace seiche {

/// A field's value at a particle: a number, a vector of the case dimension d, or a d x d tensor.
/// A tensor T is stored row-major: component a d + b holds T[a][b].
enum class FieldType { Scalar, Vector, Tensor };

/// The number of component arrays of a field: 1, d or d * d.
int component_count(FieldType type, int dimension);
/// The name of component `component`: "" for a scalar; "x", "y", "z" for a vector; "xx", "xy",
/// ... (row, then column) for a tensor.
std::string component_name(FieldType type, int dimension, int component);
/// "scalar", "vector" or "tensor", as in the case file.
const char* field_type_name(FieldType type);

/// Where a parameter's (or an input's) text came from.
enum class ValueOrigin {
  Case,          ///< a <parameter> of the case file (a case without a model, or the case's own)
  ModelDefault,  ///< the default written in the model file
  CaseSet,       ///< a <set> of the case file
  CommandLine,   ///< `--set NAME=VALUE`
};

/// A named value, evaluated from its expression (parameters may use earlier ones; `--set` overrides).
struct Parameter {
  std::string name;
  double value = 0.0;
  SourceText expression;  ///< as written in the case or model (or the --set text)
  bool overridden = false;  ///< set on the command line
  ValueOrigin origin = ValueOrigin::Case;
  bool of_model = false;  ///< declared by the model (not one of the case's own)
  std::string doc;
};

/// A parameter as code (tests, benchmarks) makes one: `name` = `value`, written as its value.
inline Parameter constant_parameter(const std::string& name, double value, const std::string& text) {
  Parameter parameter;
  parameter.name = name;
  parameter.value = value;
  parameter.expression.text = text;
  return parameter;
}

/// A model's named expression (<input>): every expression of the model and the case may use it
/// by name, as if its text were written there in parentheses (docs/models.md).
struct NamedExpression {
  std::string name;
  SourceText expression;  ///< the default, the case's <set> or the --set text
  ValueOrigin origin = ValueOrigin::ModelDefault;
  std::string doc;
  SourceLocation where;  ///< of its declaration
};

/// The model file a case uses (<case model="...">); empty name: the case holds everything itself.
struct ModelSource {
  std::string name;      ///< as written in the case
  std::string file;      ///< the file found
  std::string doc;
  SourceLocation used_at;  ///< the <case> element that names it
};

/// A per-particle field declared by the case. Built in and always present: `x` (position, vector)
/// and `id` (stable particle id, scalar, read-only).
struct FieldDecl {
  std::string name;
  FieldType type = FieldType::Scalar;
  SourceLocation where;
};

/// One assignment `field = expression` or time derivative `d(field)/dt = expression`.
struct Equation {
  std::string field;
  bool is_rate = false;  ///< true: the expression is d(field)/dt, advanced by the integrator
  SourceText expression;
  SourceLocation where;
};

/// A named sub-expression of a group (<let>): usable by name in the equations after it in its
/// group and in the group's <until> (docs/expressions.md, "Named sub-expressions").
struct Let {
  std::size_t before = 0;  ///< how many of the group's equations come before it
  NamedExpression expression;
};

/// Equations that run in order, all over the particles of `set` (empty: the first set).
/// Optionally iterated: run again until `until` (a scalar expression, usually of global reductions)
/// is non-zero, at most `max_iterations` times; hitting the cap is a warning, not a failure.
struct EquationGroup {
  std::string name;
  std::string set;
  std::vector<Equation> equations;
  std::vector<Let> lets;  ///< in order
  std::optional<SourceText> until;
  int max_iterations = 1;
  SourceLocation where;
};

/// The region a lattice fill covers, or a wall follows.
struct Shape {
  enum class Kind { Box, Ellipse, Polygon, Region };
  Kind kind = Kind::Box;
  std::array<double, 3> lower{0, 0, 0}, upper{0, 0, 0};  ///< Box
  std::array<double, 3> centre{0, 0, 0}, semi_axes{0, 0, 0};  ///< Ellipse (2D) / ellipsoid (3D)
  std::vector<std::array<double, 2>> vertices;  ///< Polygon (2D), counter-clockwise or not
  std::vector<std::vector<std::array<double, 2>>> holes;  ///< Polygon (2D): islands, each a simple ring inside vertices
  SourceText region;  ///< Region: a point is inside when this expression of x is non-zero
  SourceLocation where;
};

/// Particles placed on a lattice of spacing `spacing` inside `shape`, with initial values.
struct ParticleSet {
  std::string name;
  Shape shape;
  double spacing = 0.0;
  std::string lattice = "square";  ///< "square" or "hexagonal" (2D)
  double jitter = 0.0;             ///< random displacement, a fraction of spacing (0: none)
  unsigned jitter_seed = 1;
  /// Polygon shapes: lattice points nearer than this to an edge (the shore or an island's) are
  /// left out, before the jitter (0: none).
  double clearance = 0.0;
  std::vector<Equation> initial_values;  ///< pointwise, in order: field = expression of x and params
  SourceLocation where;
};

/// A solid wall or a periodic / mirror axis of the domain (particles/boundary implements them).
struct Boundary {
  enum class Kind { Wall, Periodic, Mirror };
  Kind kind = Kind::Wall;
  Shape shape;  ///< Wall: the basin outline (a shape of the wall registry); particles are kept inside it
  int axis = -1;  ///< Periodic / Mirror: which box axis of the domain
  SourceLocation where;
};

/// Neighbour-operator defaults of a case; every operator may override them (`kernel=`, `radius=`).
struct SphSettings {
  std::string kernel = "wendland_c2";
  std::string radius_field = "R";   ///< support radius field (R = 2h)
  std::string volume_field = "V";   ///< the measure V_j in grad, div, laplace, and of probes
  /// Diagnostics (docs/output.md): the vector field whose speed gives kinetic_energy and
  /// max_speed and whose normal part the wall confinement reflects ("": none, the columns are
  /// empty), and the field the volume column sums ("": the measure volume_field).
  std::string velocity_field;
  std::string fluid_volume_field;
  std::string pair_radius = "i";    ///< which radius a pair uses: "i", "j", "mean", "max"
  SourceLocation where;
};

struct Integrator {
  std::string scheme = "symplectic_euler";  ///< or "heun" (second order, SSP-RK2)
  SourceText time_step;                     ///< an expression, usually with global reductions
  double end_time = 0.0;
  double max_time_step = 0.0;  ///< 0: no cap
  SourceLocation where;
};

/// A probe: field values interpolated (SPH) at points or along a line, written as CSV.
struct Probe {
  std::string name;
  std::vector<std::array<double, 3>> points;  ///< for a line: its sample points, in order
  std::vector<std::string> fields;
  SourceLocation where;
};

/// A `<track>`: the paths of chosen particles, written as polylines (track_<name>.pvd,
/// time/track_recorder.hpp).
struct Track {
  std::string name;
  /// Each point picks the real particle of the first set nearest to it at t = 0.
  std::vector<std::array<double, 3>> points;
  int every = 1;  ///< a point on every path every this many steps (and at every frame)
  std::vector<std::string> fields;  ///< sampled at every point of the paths
  SourceLocation where;
};

/// An extra column of diagnostics.csv: a scalar expression of global reductions.
struct DiagnosticColumn {
  std::string name;
  SourceText expression;
  SourceLocation where;
};

/// A bound on a field, checked after every step (`<limit>`): a real particle whose value (for a
/// vector field, whose norm |v|) is above `max` or below `min` is a numerical failure (exit code
/// 3). At least one bound is given; min < max when both are.
struct FieldLimit {
  std::string field;  ///< a declared field, or "x"
  std::optional<double> min, max;
  SourceLocation where;
};

struct Output {
  int frames = 10;  ///< output frames after the initial one, evenly spaced to end_time
  std::vector<std::string> fields;  ///< empty: the default set (every declared field)
  int checkpoint_every = 1;         ///< checkpoint every N outputs (0: only when the run stops)
  SourceLocation where;
};

struct Model {
  std::string name;  ///< the case file's stem
  std::string file;  ///< path of the case file, for messages
  int dimension = 2;
  std::array<double, 3> domain_lower{0, 0, 0}, domain_upper{0, 0, 0};
  ModelSource model_source;
  std::vector<Parameter> parameters;
  std::vector<NamedExpression> inputs;
  /// <raster>s and <series> that expressions call by name: `depth_map(x)`, `wind_u(t)`.
  std::vector<DataFunctionDecl> data_functions;
  /// Every data file the case reads (rasters, shorelines, with their side files such as a
  /// shapefile's .dbf): the case hash covers their bytes.
  std::vector<std::string> data_files;
  std::vector<FieldDecl> fields;
  SphSettings sph;
  std::vector<ParticleSet> particle_sets;
  std::vector<Boundary> boundaries;
  std::vector<EquationGroup> initial_groups;  ///< run once at t = 0, after initial values
  std::vector<EquationGroup> groups;          ///< run every step, in order
  Integrator integrator;
  Output output;
  std::vector<Probe> probes;
  std::vector<Track> tracks;
  std::vector<DiagnosticColumn> diagnostics;
  std::vector<FieldLimit> limits;

  const Parameter* find_parameter(const std::string& name) const;
  const NamedExpression* find_input(const std::string& name) const;
  const FieldDecl* find_field(const std::string& name) const;
  const DataFunctionDecl* find_data_function(const std::string& name) const;
};

}  // namespace seiche
