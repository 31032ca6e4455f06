// <initialise> and <equations>: groups of equations and rates, optionally iterated.
#include <map>

#include "model_builder.hpp"
#include "seiche/time/integrator.hpp"

namespace seiche::case_reader {
namespace {

/// <let name="...">: checked against every name it could be confused with.
void read_let(const Element* item, CaseContext& context, const Model& model, EquationGroup& group) {
  Let let;
  let.before = group.equations.size();
  let.expression.name = context.word(item, "name");
  let.expression.doc = context.word(item, "doc");
  let.expression.where = context.where(item);
  let.expression.expression = context.expression(item);
  const std::string& name = let.expression.name;
  if (name.empty()) return;  // reported by the structure check
  std::string clash = ParameterScope::why_name_is_invalid(name);
  if (clash.empty() && model.find_parameter(name)) clash = "'" + name + "' is a parameter";
  if (clash.empty() && model.find_input(name)) clash = "'" + name + "' is an input of the model";
  if (clash.empty() && (model.find_field(name) || name == "x")) clash = "'" + name + "' is a field";
  for (const Let& earlier : group.lets)
    if (clash.empty() && earlier.expression.name == name)
      clash = "group '" + group.name + "' already has a <let> '" + name + "' (line " +
              std::to_string(earlier.expression.where.line) + ")";
  if (!clash.empty()) {
    context.error_at_attribute(item, "name", "bad <let> name: " + clash);
    return;
  }
  group.lets.push_back(std::move(let));
}

/// A group gives a field at most one <rate>, and no <equation> after it: the integrator applies
/// the rate once the group has run, after every equation, so a second rate would be lost and a
/// later assignment would not be the field's value. Returns false (reported) for such an item.
bool check_against_rates(const Element* item, const Equation& equation, const std::string& group,
                         std::map<std::string, const Element*>& rate_of, CaseContext& context) {
  const auto found = rate_of.find(equation.field);
  if (found == rate_of.end()) {
    if (equation.is_rate) rate_of.emplace(equation.field, item);
    return true;
  }
  const std::string first_line = std::to_string(context.where(found->second).line);
  if (equation.is_rate)
    context.error(item, "a second <rate> for '" + equation.field + "' in group '" + group +
                            "' (the first is on line " + first_line +
                            "); a group gives a field one rate: write their sum in one <rate>");
  else
    context.error(item, "an <equation> for '" + equation.field + "' after its <rate> (line " +
                            first_line + ") in group '" + group +
                            "': the rate is applied after all the group's equations, so the "
                            "assignment would not be the value of '" +
                            equation.field + "'; to assign after the advance, put the <equation> "
                            "in a later group");
  return false;
}

void read_section(const Element* section, bool runs_every_step, CaseContext& context, Model& model,
                  std::vector<EquationGroup>& groups) {
  std::map<std::string, const Element*> first;
  for (const Element* element : children(section, "group")) {
    EquationGroup group;
    group.name = context.word(element, "name");
    group.where = context.where(element);
    if (const auto [existing, inserted] = first.emplace(group.name, element); !inserted && !group.name.empty())
      context.error_at_attribute(element, "name",
                                 "duplicate group '" + group.name + "' in <" + section->Name() +
                                     "> (the first is on line " +
                                     std::to_string(context.where(existing->second).line) + ")");
    group.set = context.word(element, "particles");
    if (!group.set.empty()) {
      bool known = false;
      std::vector<std::string> names;
      for (const ParticleSet& set : model.particle_sets) {
        names.push_back(set.name);
        known = known || set.name == group.set;
      }
      if (!known) {
        std::string message = "unknown particle set '" + group.set + "' in attribute 'particles' of <group>";
        const std::string suggestion = closest_match(group.set, names);
        if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
        message += " (sets: " + join_alternatives(names) + ")";
        context.error_at_attribute(element, "particles", message);
      }
    }
    if (const auto cap = context.integer(element, "max_iterations")) {
      group.max_iterations = static_cast<int>(std::min<long long>(*cap, 1000000000LL));
    }
    std::map<std::string, const Element*> rate_of;  // field -> its <rate> in this group
    for (const Element* item = element->FirstChildElement(); item; item = item->NextSiblingElement()) {
      const std::string kind = item->Name();
      if (kind == "until") {
        group.until = context.expression(item);
        continue;
      }
      if (kind == "let") {
        read_let(item, context, model, group);
        continue;
      }
      if (kind != "equation" && kind != "rate") continue;  // unknown: reported already
      Equation equation;
      equation.field = context.word(item, "field");
      equation.is_rate = kind == "rate";
      equation.expression = context.expression(item);
      equation.where = context.where(item);
      if (equation.is_rate && !runs_every_step) {
        context.error(item, "<rate> in <initialise>: the initial groups run once, at t = 0, and "
                            "advance nothing in time; use <equation>");
        continue;
      }
      if (!equation.field.empty() &&
          !check_field_name(equation.field, item, "field", true, context, model))
        continue;
      if (!check_against_rates(item, equation, group.name, rate_of, context)) continue;
      group.equations.push_back(std::move(equation));
    }
    const bool has_items = child(element, "equation") || child(element, "rate");
    if (!has_items)
      context.error(element, "group '" + group.name + "' has no <equation> or <rate>");
    if (group.until && group.max_iterations < 2)
      context.error(element, "group '" + group.name +
                                 "' has an <until> but max_iterations=\"" +
                                 std::to_string(group.max_iterations) +
                                 "\"; an iterated group needs max_iterations of 2 or more");
    if (!group.until && group.max_iterations > 1)
      context.error(element, "group '" + group.name + "' has max_iterations=\"" +
                                 std::to_string(group.max_iterations) +
                                 "\" but no <until> (the test that ends the iteration)");
    groups.push_back(std::move(group));
  }
}

}  // namespace

void read_groups(const Element* root, CaseContext& context, Model& model) {
  if (const Element* section = child(root, "initialise"))
    read_section(section, false, context, model, model.initial_groups);
  if (const Element* section = child(root, "equations"))
    read_section(section, true, context, model, model.groups);
}

void check_assignments_of_advanced_fields(CaseContext& context, const Model& model) {
  const time::IntegratorInfo* scheme = time::find_integrator(model.integrator.scheme);
  if (scheme == nullptr || !scheme->combines_stages) return;
  std::map<std::string, const Equation*> rate_of;  // field -> its first <rate>
  for (const EquationGroup& group : model.groups)
    for (const Equation& equation : group.equations)
      if (equation.is_rate) rate_of.emplace(equation.field, &equation);
  for (const EquationGroup& group : model.groups)
    for (const Equation& equation : group.equations) {
      const auto rate = rate_of.find(equation.field);
      if (equation.is_rate || rate == rate_of.end()) continue;
      context.diagnostics().error(
          equation.where,
          "an <equation> for '" + equation.field + "', which has a <rate> (line " +
              std::to_string(rate->second->where.line) +
              "): scheme '" + model.integrator.scheme +
              "' ends the step with a combination of its stages' values, so the assignment would "
              "not be what '" + equation.field +
              "' becomes; use scheme 'symplectic_euler', or assign another field");
    }
}

}  // namespace seiche::case_reader
