// previous(f) in an iterated group (docs/expressions.md): the value f had when the current
// iteration began. A case written with previous() must iterate as often and end bitwise where
// the same case with an explicit copy field (the first equation of the group) ends, in an
// initial group and in a group of every step, for a scalar and a vector field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "case_runner.hpp"

namespace seiche::test {
namespace {

/// Newton's iteration for sqrt(2 + x.x) per particle, iterated until it stops changing, once at
/// the start and every step (where the step's drift of `target` restarts it); `count` and
/// `steps_iterated` count the iterations (diagnostics read them, so they run every step). OLD(f) is either f_old (copied by an equation) or
/// previous(f).
std::string newton_case(bool use_previous) {
  const auto old = [&](const std::string& field) {
    return use_previous ? "previous(" + field + ")" : field + "_old";
  };
  const auto copy = [&](const std::string& field) {
    return use_previous ? std::string() : "<equation field=\"" + field + "_old\">" + field + "</equation>";
  };
  return R"(<?xml version="1.0"?>
<case dimension="2">
  <parameters> <parameter name="dx">0.5</parameter> </parameters>
  <domain lower="-1, -1" upper="4, 4"/>
  <fields>
    <field name="q"/> <field name="q_old"/> <field name="target"/> <field name="count"/>
    <field name="steps_iterated"/> <field name="change"/>
    <field name="w" type="vector"/> <field name="w_old" type="vector"/> <field name="w_change" type="vector"/>
  </fields>
  <particles name="p" spacing="dx">
    <box lower="0, 0" upper="3, 3"/>
    <initial field="target">2 + x.x</initial>
    <initial field="q">1 + x.y</initial>
    <initial field="w">vec(1 + x.x, 2 + x.y)</initial>
  </particles>
  <initialise>
    <group name="newton" max_iterations="60">
      )" + copy("q") + copy("w") + R"(
      <equation field="q">0.5*(q + target/q)</equation>
      <equation field="w">0.5*(w + vec(target/w.x, 2*target/w.y))</equation>
      <equation field="count">count + 1</equation>
      <until><![CDATA[ max_all(abs(q - )" + old("q") + R"()/q + norm(w - )" + old("w") + R"()) < 1e-13 ]]></until>
    </group>
  </initialise>
  <equations>
    <group name="drift">
      <equation field="target">target*(1 + 1e-3)</equation>
    </group>
    <group name="follow" max_iterations="8">
      )" + copy("q") + copy("w") + R"(
      <equation field="q">0.5*(q + target/q)</equation>
      <equation field="change">q - )" + old("q") + R"(</equation>
      <equation field="w">0.5*(w + vec(target/w.x, 2*target/w.y))</equation>
      <equation field="w_change">w - )" + old("w") + R"(</equation>
      <equation field="steps_iterated">steps_iterated + 1</equation>
      <until><![CDATA[ max_all(abs(q - )" + old("q") + R"()) < 1e-9 ]]></until>
    </group>
  </equations>
  <integrator scheme="symplectic_euler" end_time="5">
    <time_step>1</time_step>
  </integrator>
  <output frames="1" fields="q, change, w_change, count, steps_iterated"/>
  <!-- Diagnostics are roots of the dead-code analysis: every equation runs every step. -->
  <diagnostic name="iterations">max_all(steps_iterated)</diagnostic>
  <diagnostic name="changes">max_all(abs(change) + norm(w_change) + w.x)</diagnostic>
</case>
)";
}

std::unique_ptr<time::Simulation> run_newton(bool use_previous) {
  auto simulation = make_simulation_from_text(use_previous ? "previous_value_previous" : "previous_value_copy",
                                              newton_case(use_previous));
  if (simulation) {
    EXPECT_EQ(simulation->run().status, time::RunStatus::Finished);
  }
  return simulation;
}

TEST(PreviousValue, IteratesAndEndsBitwiseLikeAnExplicitCopyField) {
  const auto with_copy = run_newton(false);
  const auto with_previous = run_newton(true);
  ASSERT_TRUE(with_copy && with_previous);
  const ParticleStore& a = with_copy->store();
  const ParticleStore& b = with_previous->store();
  ASSERT_EQ(a.real_count(), b.real_count());
  const std::size_t n = a.real_count();
  for (const char* name : {"q", "change", "count", "steps_iterated", "w", "w_change"}) {
    const FieldId fa = with_copy->field(name), fb = with_previous->field(name);
    for (int c = 0; c < a.component_count(fa); ++c)
      EXPECT_EQ(std::memcmp(a.component(fa, c), b.component(fb, c), n * sizeof(double)), 0) << name;
  }
  // The iterations happened: Newton from 1 + y to sqrt(2 + x) takes several, and every step
  // (5 of them) iterates at least twice (once to change, once to see no change).
  const double* count = b.component(with_previous->field("count"), 0);
  const double* steps = b.component(with_previous->field("steps_iterated"), 0);
  EXPECT_GE(count[0], 4.0);
  EXPECT_LT(count[0], 60.0);
  EXPECT_GE(steps[0], 10.0);
  EXPECT_LE(steps[0], 40.0);
  // Independently: q is the root, and `change` is the change over the last iteration of the
  // last step, which converged (so it is tiny), and not the last step's whole change.
  const double* q = b.component(with_previous->field("q"), 0);
  const double* change = b.component(with_previous->field("change"), 0);
  const double* target = b.component(with_previous->field("target"), 0);
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(q[k], std::sqrt(target[k]), 1e-12 * q[k]);
    EXPECT_LT(std::abs(change[k]), 1e-9);
  }
}

}  // namespace
}  // namespace seiche::test
