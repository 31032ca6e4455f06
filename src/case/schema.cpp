// The schema table of the case format. Adding an element or attribute is one entry here; the
// reader's validation, its defaults and the reference in docs/case-format.md all follow from it.
#include "seiche/case/schema.hpp"

#include <deque>
#include <string>

#include "seiche/particles/kernel.hpp"
#include "seiche/particles/wall_shapes.hpp"
#include "seiche/time/integrator.hpp"

namespace seiche::case_schema {
namespace {

using T = ValueType;

AttributeSchema required(std::string_view name, ValueType type, std::string_view doc,
                         Bound bound = Bound::None) {
  return {name, type, true, "", {}, bound, doc};
}
AttributeSchema optional(std::string_view name, ValueType type, std::string_view default_value,
                         std::string_view doc, Bound bound = Bound::None) {
  return {name, type, false, default_value, {}, bound, doc};
}
/// A choice that may be absent (no default value: the reader decides what absence means).
AttributeSchema optional_choice(std::string_view name, std::vector<std::string_view> allowed,
                                std::string_view doc) {
  return {name, T::Choice, false, "", std::move(allowed), Bound::None, doc};
}
AttributeSchema choice(std::string_view name, std::vector<std::string_view> allowed,
                       std::string_view default_value, std::string_view doc) {
  return {name, T::Choice, default_value.empty(), default_value, std::move(allowed), Bound::None,
          doc};
}

/// Views of `names`, kept alive here: the schema outlives any registry change.
std::vector<std::string_view> kept_names(const std::vector<std::string>& names) {
  static std::deque<std::string> storage;
  std::vector<std::string_view> views;
  for (const std::string& name : names) views.emplace_back(storage.emplace_back(name));
  return views;
}

// The choice lists that extensions grow come from their registries (kernels, integrators), read
// when the schema is first used.
std::vector<std::string_view> kernel_names() {
  std::vector<std::string> names;
  for (const KernelInfo& info : kernel_registry()) names.push_back(info.name);
  return kept_names(names);
}
std::vector<std::string_view> integrator_names() {
  std::vector<std::string> names;
  for (const time::IntegratorInfo& info : time::integrator_registry()) names.push_back(info.name);
  return kept_names(names);
}
const std::vector<std::string_view> axis_names = {"x", "y", "z"};

/// The parents of a shape element: <particles>, and <wall> when the wall registry
/// (particles/wall_shapes.hpp) has the shape.
std::vector<std::string_view> shape_parents(std::string_view shape) {
  std::vector<std::string_view> parents = {"particles"};
  for (const WallShapeEntry& entry : wall_shapes())
    if (entry.element == shape) parents.push_back("wall");
  return parents;
}

/// The description of <wall>, naming the registry's shapes.
std::string_view wall_description() {
  static const std::string text = [] {
    std::string shapes;
    const auto& entries = wall_shapes();
    for (std::size_t k = 0; k < entries.size(); ++k)
      shapes += (k == 0 ? "" : k + 1 == entries.size() ? " or " : ", ") + std::string(entries[k].summary);
    return "A solid wall following " + shapes +
           ": particles are kept inside it and mirrored across it (docs/particles.md, \"Ghost "
           "particles\").";
  }();
  return text;
}

std::vector<ElementSchema> make_elements() {
  return {
      {"case", {}, Occurs::Once, "", Content::Empty,
       "The root element of a case file: one simulation case.",
       {optional_choice("dimension", {"1", "2", "3"},
                        "Space dimension: the number of components of every vector (positions, "
                        "vector fields, points). Required without a model; with one, the model's "
                        "(and, when given, it must agree)."),
        optional("model", T::Text, "",
                 "The model the case uses: a name NAME (the file NAME.xml, looked up beside the "
                 "case, then in SEICHE_MODEL_PATH, then in the models/ folder) or a path ending "
                 "in .xml, relative to the case file."),
        optional("crs", T::Text, "",
                 "The coordinate reference system of the case's coordinates (e.g. EPSG:32633, "
                 "projected, in metres): every raster without a time axis must be in it, and "
                 "shoreline files and rasters with a time axis in another CRS are reprojected "
                 "into it. Without it, every file must be in one projected CRS in metres "
                 "(docs/real-lakes.md).")}},
      {"model", {}, Occurs::Once, "", Content::Empty,
       "The root element of a model file: parameters, inputs, fields, initial values, equation "
       "groups, limits, diagnostics and the integrator, for cases to use.",
       {choice("dimension", {"1", "2", "3"}, "", "Space dimension of every case that uses it."),
        optional("doc", T::Text, "", "What the model is, in a line.")}},

      {"parameters", {"case", "model"}, Occurs::Optional, "", Content::Empty,
       "Named numbers usable in every numeric attribute and every expression.", {}},
      {"parameter", {"parameters"}, Occurs::Many, "", Content::Parameter,
       "A parameter; its text is a parameter expression that may use earlier parameters. "
       "`--set NAME=VALUE` replaces the text. In a model, a parameter without text is one "
       "every case must <set>.",
       {required("name", T::Name, "The parameter's name (unique; not a field name)."),
        optional("doc", T::Text, "", "What the parameter means, with its unit.")}},
      {"input", {"parameters"}, Occurs::Many, "", Content::Expression,
       "A model's named expression that a case may <set> (e.g. the bed z(x)); its text is the "
       "default, and without text every case must set it. Every expression of the model and the "
       "case may use it by name (docs/models.md).",
       {required("name", T::Name, "The input's name (unique among parameters, inputs and fields)."),
        optional("doc", T::Text, "", "What the input means, with its unit.")}},
      {"set", {"parameters"}, Occurs::Many, "", Content::Parameter,
       "In a case with a model: the value of one of the model's parameters (a parameter "
       "expression) or inputs (an expression), replacing its default.",
       {required("name", T::Name, "The model parameter or input it sets.")}},

      {"raster", {"case"}, Occurs::Many, "", Content::Empty,
       "A raster file (GeoTIFF, ESRI ASCII grid, NetCDF, anything GDAL reads) that every "
       "expression may sample by its name: `NAME(x)` is the band's value at the 2D position x, "
       "bilinear between cell centres, no-data cells left out (docs/real-lakes.md). With a time "
       "axis (`times` or `time_metadata`) it is a field in space and time, one band per time: "
       "`NAME(x, t)`, linear in time, the points reprojected from the case's crs when the raster "
       "is in another, e.g. longitude and latitude (docs/forcing.md, \"Wind fields\"). 2D cases "
       "only.",
       {required("name", T::Name, "The name expressions call it by (not a parameter's, an input's or a field's)."),
        required("file", T::Text, "The raster file, relative to the case file's folder."),
        optional("band", T::Integer, "1",
                 "The band sampled (from 1); with a time axis, the band of the first time.",
                 Bound::AtLeastOne),
        optional("crs", T::Text, "",
                 "The CRS of a file that carries none (an ESRI ASCII grid without .prj), e.g. "
                 "EPSG:23700."),
        optional("variable", T::Text, "",
                 "A NetCDF file's variable to read (GDAL's NETCDF:\"file\":variable), e.g. u10."),
        optional("times", T::Numbers, "",
                 "A time axis: the times of the bands from `band` on, in seconds of the run, "
                 "increasing: \"0, 3600, 2*3600\"."),
        optional("time_metadata", T::Text, "",
                 "A time axis read from the file: the metadata item of each band (from `band` to "
                 "the last) that holds its time, e.g. NETCDF_DIM_time; the time in seconds is "
                 "(value - time_origin) * time_unit."),
        optional("time_unit", T::Number, "1",
                 "With `time_metadata`: seconds per unit of the file's times (3600 for hours).",
                 Bound::Positive),
        optional("time_origin", T::Number, "0",
                 "With `time_metadata`: the file's time at the run's t = 0, in the file's unit.")}},

      {"series", {"case"}, Occurs::Many, "", Content::Empty,
       "A CSV file of time series (a header line of column names, then one row per time) whose "
       "columns expressions read as functions of t: each <column> and <wind> child declares "
       "functions `NAME(t)`, linear between the file's times. The series must cover the run, "
       "t = 0 to end_time, or the case is refused (docs/forcing.md).",
       {required("file", T::Text, "The CSV file, relative to the case file's folder."),
        optional("time", T::Text, "time", "The column of times: seconds from t = 0, or, with "
                 "start, ISO 8601 dates (2024-05-01T06:00:00Z) whose times are counted from it."),
        optional("start", T::Text, "",
                 "The instant of t = 0, an ISO 8601 date and time (2024-05-01T00:00:00Z; without "
                 "an offset, UTC): the time column then holds dates.")}},
      {"column", {"series"}, Occurs::Many, "", Content::Empty,
       "A column of its <series> as a function of t: `NAME(t)`.",
       {required("name", T::Name, "The name expressions call it by (not a parameter's, an "
                 "input's, a field's or another data function's)."),
        optional("column", T::Text, "", "The CSV column read (by default the one called NAME).")}},
      {"wind", {"series"}, Occurs::Many, "", Content::Empty,
       "A wind given by its speed and meteorological direction (degrees clockwise from north, "
       "the direction it blows from), as two functions of t: its east and north components, "
       "u = -speed sin(direction), v = -speed cos(direction). The components are interpolated in "
       "time, never the angle.",
       {required("u", T::Name, "The name of the east component's function, m/s."),
        required("v", T::Name, "The name of the north component's function, m/s."),
        optional("speed", T::Text, "speed", "The column of speeds (not negative), m/s."),
        optional("direction", T::Text, "direction",
                 "The column of directions, degrees clockwise from north, where the wind "
                 "comes from.")}},

      {"domain", {"case"}, Occurs::Once, "", Content::Empty,
       "The box every particle must stay in (a particle leaving it stops the run).",
       {required("lower", T::Vector, "Lower corner."),
        required("upper", T::Vector, "Upper corner (greater than lower on every axis).")}},

      {"sph", {"case", "model"}, Occurs::Optional, "", Content::Empty,
       "Defaults of the neighbour operators (grad, div, laplace); each operator may override them.",
       {choice("kernel", kernel_names(), "wendland_c2", "The SPH kernel."),
        optional("radius", T::Name, "R", "The field holding each particle's support radius (R = 2h)."),
        optional("volume", T::Name, "V",
                 "The field holding each particle's measure V_j (also the probes' weights)."),
        optional("velocity", T::Name, "",
                 "The vector field of the particles' velocity: diagnostics' kinetic_energy and "
                 "max_speed, and the normal velocity a wall reflects. Without it those columns "
                 "are empty and confinement moves positions only."),
        optional("fluid_volume", T::Name, "",
                 "The field diagnostics' volume column sums and kinetic energy weights (the "
                 "volume of fluid a particle carries; default: the measure `volume`)."),
        choice("pair", {"i", "j", "mean", "max"}, "i",
               "The support radius a pair i-j uses: R_i, R_j, their mean or their maximum.")}},

      {"fields", {"case", "model"}, Occurs::Optional, "", Content::Empty,
       "The per-particle fields (besides the built-in position `x` and `id`).", {}},
      {"field", {"fields"}, Occurs::Many, "", Content::Empty, "A per-particle field.",
       {required("name", T::Name, "The field's name (unique; not a parameter name)."),
        choice("type", {"scalar", "vector", "tensor"}, "scalar",
               "A number, a vector of `dimension` components, or a `dimension` x `dimension` tensor "
               "(stored row-major; docs/expressions.md, \"Tensors\")."),
        optional("doc", T::Text, "", "What the field means, with its unit.")}},

      {"particles", {"case"}, Occurs::OneOrMore, "", Content::Empty,
       "A particle set: a lattice of points inside one shape, then initial values. The first "
       "set is the one written to the main .pvd collection.",
       {required("name", T::Name, "The set's name (unique)."),
        required("spacing", T::Number, "The lattice spacing dx.", Bound::Positive),
        choice("lattice", {"square", "hexagonal"}, "square",
               "Square (any dimension) or hexagonal (2D only; rows dx*sqrt(3)/2 apart)."),
        optional("jitter", T::Number, "0",
                 "Random displacement of each coordinate, at most jitter*dx (0 <= jitter < 0.5).",
                 Bound::BelowHalf),
        optional("seed", T::Integer, "1", "Seed of the jitter's random numbers.", Bound::NonNegative),
        optional("clearance", T::Number, "0",
                 "Polygon shapes: lattice points nearer than this to an edge (the shore, an "
                 "island) are left out (0: none).",
                 Bound::NonNegative)}},

      {"box", shape_parents("box"), Occurs::Optional, "shape", Content::Empty,
       "An axis-aligned box (an interval in 1D).",
       {required("lower", T::Vector, "Lower corner."),
        required("upper", T::Vector, "Upper corner (greater than lower on every axis).")}},
      {"ellipse", shape_parents("ellipse"), Occurs::Optional, "shape", Content::Empty,
       "An axis-aligned ellipse (an interval in 1D, an ellipsoid in 3D).",
       {required("centre", T::Vector, "Its centre."),
        required("semi_axes", T::Vector, "Its semi-axes along x, y, z.", Bound::Positive)}},
      {"polygon", shape_parents("polygon"), Occurs::Optional, "shape", Content::Empty,
       "A simple polygon (2D only), vertices in either orientation, with any number of <hole>s "
       "(islands): the water is inside the outer ring and outside every hole. Written in the case "
       "(`vertices`) or read from a vector file (`file`: a shoreline, its interior rings the "
       "islands).",
       {optional("vertices", T::Points, "", "At least three vertices: \"x,y; x,y; x,y\" (or give `file`)."),
        optional("file", T::Text, "",
                 "A vector file (GeoJSON, Shapefile, GeoPackage, anything GDAL reads), relative to "
                 "the case file's folder: the polygon is one of its features (docs/real-lakes.md)."),
        optional("layer", T::Text, "", "With `file`: the layer (default: the file's only one)."),
        optional("feature", T::Integer, "",
                 "With `file`: the feature's position in the layer, from 0 (default: the layer's "
                 "only feature).", Bound::NonNegative),
        optional("field", T::Text, "",
                 "With `file`: choose the feature whose attribute `field` is `value` instead."),
        optional("value", T::Text, "", "With `field`: the attribute value of the feature."),
        optional("crs", T::Text, "", "With `file`: the CRS of a file that carries none.")}},
      {"hole", {"polygon"}, Occurs::Many, "", Content::Empty,
       "An island of its <polygon>: a simple ring strictly inside the outer ring, touching "
       "neither it nor another hole.",
       {required("vertices", T::Points, "At least three vertices: \"x,y; x,y; x,y\".")}},
      {"region", {"particles"}, Occurs::Optional, "shape", Content::Expression,
       "The domain box's lattice points where the expression (of `x` and parameters) is non-zero.",
       {}},
      {"initial", {"particles", "model"}, Occurs::Many, "", Content::Expression,
       "An initial value, evaluated per particle in order (of `x`, parameters and fields set "
       "before it).",
       {required("field", T::Name, "The declared field it sets.")}},

      {"boundaries", {"case"}, Occurs::Optional, "", Content::Empty,
       "Solid walls and periodic or mirror axes of the domain.", {}},
      {"wall", {"boundaries"}, Occurs::Many, "", Content::Empty, wall_description(), {}},
      {"periodic", {"boundaries"}, Occurs::Many, "", Content::Empty,
       "The domain is periodic along an axis.",
       {choice("axis", axis_names, "", "The axis (below the dimension).")}},
      {"mirror", {"boundaries"}, Occurs::Many, "", Content::Empty,
       "Both domain faces normal to an axis are mirror walls.",
       {choice("axis", axis_names, "", "The axis (below the dimension).")}},

      {"initialise", {"case", "model"}, Occurs::Optional, "", Content::Empty,
       "Equation groups run once at t = 0, after the initial values.", {}},
      {"equations", {"case", "model"}, Occurs::Optional, "", Content::Empty,
       "Equation groups run every time step, in order.", {}},
      {"group", {"initialise", "equations"}, Occurs::Many, "", Content::Empty,
       "Equations run in order over one particle set; optionally iterated until a test holds.",
       {required("name", T::Name, "The group's name (unique within its section)."),
        optional("particles", T::Name, "", "The particle set it runs over (default: the first)."),
        optional("max_iterations", T::Integer, "1",
                 "Iteration cap; more than 1 needs an <until>. Hitting it is a warning.",
                 Bound::AtLeastOne)}},
      {"equation", {"group"}, Occurs::Many, "", Content::Expression,
       "An assignment field = expression.",
       {required("field", T::Name, "The declared field (or `x`) it assigns.")}},
      {"rate", {"group"}, Occurs::Many, "", Content::Expression,
       "A time derivative d(field)/dt = expression, advanced by the integrator (not in <initialise>).",
       {required("field", T::Name, "The declared field (or `x`) it advances.")}},
      {"let", {"group"}, Occurs::Many, "", Content::Expression,
       "A named sub-expression: the equations after it in its group (and the group's <until>) "
       "may use its name for its value.",
       {required("name", T::Name, "Its name (not a parameter's, an input's or a field's)."),
        optional("doc", T::Text, "", "What it means, with its unit.")}},
      {"until", {"group"}, Occurs::Optional, "", Content::Expression,
       "The stop test of an iterated group: iterate until it is non-zero.", {}},

      {"integrator", {"case", "model"}, Occurs::Optional, "", Content::Empty,
       "Time integration (exactly once: in the model, or in a case without one).",
       {choice("scheme", integrator_names(), "symplectic_euler",
               "The time integrator: a name of the integrator registry (docs/integrators.md)."),
        required("end_time", T::Number, "When the run ends.", Bound::Positive),
        optional("max_dt", T::Number, "0", "Cap on the time step (0: none).", Bound::NonNegative)}},
      {"time_step", {"integrator"}, Occurs::Once, "", Content::Expression,
       "The time step, e.g. a CFL condition over global reductions.", {}},

      {"output", {"case", "model"}, Occurs::Optional, "", Content::Empty,
       "What is written, and when (a case's replaces its model's).",
       {optional("frames", T::Integer, "10",
                 "Output frames after the initial one, evenly spaced to end_time.", Bound::AtLeastOne),
        optional("fields", T::Names, "", "Fields written (default: every declared field)."),
        optional("checkpoint_every", T::Integer, "1",
                 "A checkpoint every N frames (0: only when the run stops, which always writes "
                 "one); `--checkpoint-every` overrides it, `--keep-checkpoints` (default 2) "
                 "keeps the newest.", Bound::NonNegative)}},
      {"probe", {"case"}, Occurs::Many, "", Content::Empty,
       "Field values interpolated at fixed points, written as probe_<name>.csv.",
       {required("name", T::Name, "The probe's name (unique among probes and transects)."),
        required("fields", T::Names, "The fields sampled."),
        required("points", T::Points, "The sample points: \"x,y; x,y\".")}},
      {"transect", {"case"}, Occurs::Many, "", Content::Empty,
       "Field values interpolated at evenly spaced points along a segment.",
       {required("name", T::Name, "The transect's name (unique among probes and transects)."),
        required("fields", T::Names, "The fields sampled."),
        required("from", T::Vector, "The first point."),
        required("to", T::Vector, "The last point."),
        required("points", T::Integer, "How many points, ends included.", Bound::AtLeastTwo)}},
      {"track", {"case"}, Occurs::Many, "", Content::Empty,
       "The paths of chosen particles, written at every frame as polylines in "
       "track_<name>_NNNNNN.vtp, listed in track_<name>.pvd; periodic axes unwrapped (docs/output.md, \"Tracks\").",
       {required("name", T::Name, "The track's name (unique among tracks)."),
        required("points", T::Points,
                 "One point per path: \"x,y; x,y\". Each follows the first set's particle nearest to it at t = 0."),
        optional("every", T::Integer, "1", "A point on every path every this many steps (and at every frame).",
                 Bound::AtLeastOne),
        optional("fields", T::Names, "", "Fields sampled at every point of the paths (default: none).")}},
      {"diagnostic", {"case", "model"}, Occurs::Many, "", Content::Expression,
       "An extra column of diagnostics.csv: a scalar expression of global reductions.",
       {required("name", T::Name, "The column's name (unique; not a built-in column).")}},
      {"limit", {"case", "model"}, Occurs::Many, "", Content::Empty,
       "A bound on a field, checked after every step: a particle outside it stops the run as a "
       "numerical failure (exit code 3) and the last good state is written.",
       {required("field", T::Name, "The declared field (or `x`) it bounds; for a vector field, its norm; for a tensor "
                 "field, its Frobenius norm."),
        optional("min", T::Number, "", "The lowest value allowed (at least one of min and max)."),
        optional("max", T::Number, "", "The highest value allowed (greater than min).")}},
  };
}

}  // namespace

const std::vector<ElementSchema>& elements() {
  static const std::vector<ElementSchema> table = make_elements();
  return table;
}

const ElementSchema* find_element(std::string_view name, std::string_view parent) {
  for (const ElementSchema& element : elements()) {
    if (element.name != name) continue;
    if (parent.empty() && element.parents.empty()) return &element;
    for (std::string_view allowed_parent : element.parents)
      if (allowed_parent == parent) return &element;
  }
  return nullptr;
}

const AttributeSchema* find_attribute(const ElementSchema& element, std::string_view name) {
  for (const AttributeSchema& attribute : element.attributes)
    if (attribute.name == name) return &attribute;
  return nullptr;
}

std::vector<std::string> child_names(std::string_view parent) {
  std::vector<std::string> names;
  for (const ElementSchema& element : elements())
    for (std::string_view allowed_parent : element.parents)
      if (allowed_parent == parent) names.emplace_back(element.name);
  return names;
}

std::string type_name(ValueType type) {
  switch (type) {
    case ValueType::Number: return "number";
    case ValueType::Integer: return "integer";
    case ValueType::Vector: return "vector";
    case ValueType::Points: return "points";
    case ValueType::Numbers: return "numbers";
    case ValueType::Name: return "name";
    case ValueType::Names: return "names";
    case ValueType::Choice: return "choice";
    case ValueType::Text: return "text";
  }
  return "?";
}

std::string occurs_name(Occurs occurs) {
  switch (occurs) {
    case Occurs::Optional: return "at most once";
    case Occurs::Once: return "exactly once";
    case Occurs::Many: return "any number";
    case Occurs::OneOrMore: return "at least once";
  }
  return "?";
}

std::string bound_text(Bound bound) {
  switch (bound) {
    case Bound::None: return "";
    case Bound::Positive: return "> 0";
    case Bound::NonNegative: return ">= 0";
    case Bound::AtLeastOne: return ">= 1";
    case Bound::AtLeastTwo: return ">= 2";
    case Bound::BelowHalf: return ">= 0 and < 0.5";
  }
  return "";
}

}  // namespace seiche::case_schema
