/// \file
/// \brief Plan::describe: the listing `seiche check` prints — fields, then every program with
/// its stages (kind, set, what each computes, its stores and fused sums), then what was skipped.
#include <sstream>

#include "seiche/expr/plan.hpp"

namespace seiche::plan {

namespace {

const char* kind_name(Stage::Kind kind) {
  switch (kind) {
    case Stage::Kind::Pointwise: return "pointwise";
    case Stage::Kind::Pair: return "pair pass";
    case Stage::Kind::Reduction: return "reduction";
    case Stage::Kind::Scalar: return "scalar";
  }
  return "?";
}

const char* reduction_name(ReductionKind kind) {
  switch (kind) {
    case ReductionKind::Minimum: return "min";
    case ReductionKind::Maximum: return "max";
    case ReductionKind::Sum: return "sum";
    case ReductionKind::Mean: return "mean";
  }
  return "?";
}

const char* role_name(PlanField::Role role) {
  switch (role) {
    case PlanField::Role::Position: return "position";
    case PlanField::Role::Declared: return "declared";
    case PlanField::Role::Rate: return "rate";
    case PlanField::Role::Temporary: return "temporary";
    case PlanField::Role::WallImage: return "wall image";
  }
  return "?";
}

std::string field_component(const Plan& plan, int field, int component) {
  if (field < 0 || field >= static_cast<int>(plan.fields.size())) return "?";
  const PlanField& f = plan.fields[field];
  if (f.type == FieldType::Scalar) return f.name;
  return f.name + "." + component_name(f.type, plan.dimension, component);
}

void describe_program(std::ostringstream& out, const Plan& plan, const std::string& title, const Program& program,
                      const std::string& indent = "") {
  if (program.empty()) return;
  out << indent << title << ": " << program.stages.size() << " stage" << (program.stages.size() == 1 ? "" : "s") << "\n";
  for (std::size_t k = 0; k < program.stages.size(); ++k) {
    const Stage& stage = program.stages[k];
    out << indent << "  stage " << k + 1 << " [" << kind_name(stage.kind) << ", set " << stage.set << ", "
        << stage.code.size() << " instructions]";
    if (stage.kind == Stage::Kind::Pair) {
      out << " radius " << field_component(plan, stage.radius_field, 0) << ", " << stage.stores.size()
          << " fused sum" << (stage.stores.size() == 1 ? "" : "s") << "; reads at j:";
      for (const auto& [field, component] : stage.fields_read_at_j) out << ' ' << field_component(plan, field, component);
    }
    out << "\n" << indent << "    computes: " << stage.description << "\n";
    if (!stage.stores.empty()) {
      out << indent << "    stores:";
      for (const Store& store : stage.stores) out << ' ' << field_component(plan, store.field, store.component);
      out << "\n";
    }
    if (stage.kind == Stage::Kind::Reduction || stage.kind == Stage::Kind::Scalar) {
      out << indent << "    result: ";
      if (stage.kind == Stage::Kind::Reduction) out << reduction_name(stage.reduction) << " over the set -> ";
      const int slot = stage.reduction_slot;
      out << "scalar " << slot << " (" << (slot >= 0 && slot < static_cast<int>(plan.scalars.size()) ? plan.scalars[slot] : "?") << ")\n";
    }
  }
}

}  // namespace

std::string Plan::describe() const {
  std::ostringstream out;
  out << "plan (" << dimension << "D)\n";
  out << "fields:";
  for (const PlanField& field : fields) {
    out << "\n  " << field.name << " (" << field_type_name(field.type) << ", "
        << role_name(field.role);
    if (field.role == PlanField::Role::Rate && field.rate_of >= 0) out << " of " << fields[field.rate_of].name;
    if (field.written_to_output) out << ", output";
    out << ")";
  }
  out << "\n";
  if (!data_functions.empty()) {
    out << "data functions:";
    for (const PlanDataFunction& data : data_functions) out << "\n  " << data.function->describe();
    out << "\n";
  }
  for (std::size_t s = 0; s < region_tests.size(); ++s)
    describe_program(out, *this, "region test of set " + std::to_string(s), region_tests[s]);
  for (const GroupPlan& group : initial) describe_program(out, *this, "initial: " + group.name, group.body);
  for (const GroupPlan& group : groups) {
    describe_program(out, *this, "group '" + group.name + "'", group.body);
    if (!group.until.empty())
      describe_program(out, *this, "until (at most " + std::to_string(group.max_iterations) + " iterations)", group.until,
                       "  ");
    for (const auto& [field, rate] : group.rates)
      out << "  integrates " << fields[field].name << " with " << fields[rate].name << "\n";
  }
  describe_program(out, *this, "time step", time_step);
  describe_program(out, *this, "output only (run on output steps)", output_only);
  for (const auto& [name, program] : diagnostics) describe_program(out, *this, "diagnostic '" + name + "'", program);
  if (!skipped.empty()) {
    out << "skipped:\n";
    for (const std::string& item : skipped) out << "  " << item << "\n";
  }
  return out.str();
}

}  // namespace seiche::plan
