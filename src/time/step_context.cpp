#include "seiche/time/integrator.hpp"

namespace seiche::time {

StepContext::StepContext(const plan::Plan& plan, ParticleStore& store, Executor& executor,
                         const GhostBoundary* walls, FieldId velocity_field)
    : plan_(plan),
      store_(store),
      executor_(executor),
      walls_(walls),
      velocity_field_(velocity_field),
      moves_neighbours_(plan.fields.size(), false) {
  if (!moves_neighbours_.empty()) moves_neighbours_[0] = true;
  auto mark_radii = [&](const plan::Program& program) {
    for (const plan::Stage& stage : program.stages)
      if (stage.kind == plan::Stage::Kind::Pair && stage.radius_field >= 0 &&
          stage.radius_field < static_cast<int>(moves_neighbours_.size()))
        moves_neighbours_[stage.radius_field] = true;
  };
  for (const plan::GroupPlan& group : plan.groups) {
    mark_radii(group.body);
    mark_radii(group.until);
  }
  mark_radii(plan.time_step);
  mark_radii(plan.output_only);
}

void StepContext::set_time(double t, double dt) {
  executor_.set_scalar(plan::kTimeSlot, t);
  executor_.set_scalar(plan::kTimeStepSlot, dt);
}

void StepContext::run_group(const plan::GroupPlan& group) {
  bool converged = true;
  executor_.run_group(group, converged);
  if (!converged) capped_groups_.push_back(group.name);
}

void StepContext::advance(int set, int field, int rate, double scale) {
  const FieldId target = executor_.store_field(field);
  const FieldId derivative = executor_.store_field(rate);
  const std::size_t begin = store_.set_begin(set), end = store_.set_end(set);
  for (int c = 0; c < store_.component_count(target); ++c) {
    double* value = store_.component(target, c);
    const double* change = store_.component(derivative, c);
    for (std::size_t i = begin; i < end; ++i) value[i] += scale * change[i];
  }
  field_changed(field);
}

void StepContext::field_changed(int field) {
  if (field < 0 || field >= static_cast<int>(moves_neighbours_.size()) || !moves_neighbours_[field])
    return;
  if (field == 0 && walls_ != nullptr && !walls_->empty()) {
    std::size_t reflected = 0;
    walls_->confine(store_, velocity_field_, &reflected);
    confined_particles_ += reflected;
  }
  executor_.positions_changed();
}

}  // namespace seiche::time
