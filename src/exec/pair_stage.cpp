/// \file
/// \brief Pair stages: one fused pass over the CSR neighbour list in gather form.
///
/// The particles are cut into chunks of about equal pair counts (16 per thread, taken by
/// whichever thread is free). The pairs of a chunk's particles are contiguous in the list, so
/// they are cut into blocks of kBlockLanes pairs (a block may span several particles i); the j
/// indices are read in place
/// from the list, and the block's runs of equal i are found once. Each instruction is one loop
/// over the block's lanes: LoadField broadcasts the i value over its run, LoadFieldJ gathers at
/// j, the kernel ops call the batch kernels. What depends on i alone is taken once per run, as a
/// hand-written loop hoists it out of its neighbour loop: a fused operand at i is one broadcast
/// value per run, and a kernel whose support radius is a field at i runs run by run with 1/R
/// computed once (prepared_code.hpp). Each store's register is then added lane by lane, in
/// list order, to the running sum of its particle: every particle's sum has the same rounding
/// whatever the blocking or the thread count.
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "data_call.hpp"
#include "pair_pass.hpp"
#include "particle_block.hpp"
#include "prepared_code.hpp"
#include "register_block.hpp"
#include "seiche/core/simd_clones.hpp"
#include "stage_runners.hpp"

namespace seiche::exec {
namespace {

/// The lanes of a block of pairs: runs of consecutive lanes with the same particle i.
struct PairBlock {
  const std::uint32_t* neighbour = nullptr;  ///< j of lane l
  int lanes = 0;
  int run_count = 0;
  std::uint32_t run_particle[kBlockLanes];  ///< i of run r
  int run_start[kBlockLanes + 1];           ///< lanes [run_start[r], run_start[r + 1])
};

/// Operand accessors of the superinstructions: a register, a field gathered at j, or a field at
/// i, which is one value over a run (lanes of one particle) and so is read once per run and
/// broadcast, as the hand-written loop hoists it out of its neighbour loop.
struct FromRegister {
  static constexpr bool kPerRun = false;
  const double* values;
  double operator()(int l) const { return values[l]; }
  FromRegister at_particle(std::uint32_t) const { return *this; }
};
struct GatheredAtJ {
  static constexpr bool kPerRun = false;
  const double* field;
  const std::uint32_t* neighbour;
  double operator()(int l) const { return field[neighbour[l]]; }
  GatheredAtJ at_particle(std::uint32_t) const { return *this; }
};
struct Broadcast {
  double value;
  double operator()(int) const { return value; }
};
struct FieldAtI {
  static constexpr bool kPerRun = true;
  const double* field;
  Broadcast at_particle(std::uint32_t i) const { return Broadcast{field[i]}; }
};

/// dst[l] = a(l) op b(l) over lanes [begin, end). `omp simd`: dst is a block register, which no
/// operand aliases except at the same lane (a register operand), so there is no dependence between
/// lanes and the loop vectorises (GCC's generic tuning builds a gather at j from element loads).
template <class A, class B>
[[gnu::always_inline]] inline void fused_binary(plan::OpCode op, double* dst, A a, B b, int begin,
                                                int end) {
  switch (op) {
    case plan::OpCode::Add:
#pragma omp simd
      for (int l = begin; l < end; ++l) dst[l] = a(l) + b(l);
      break;
    case plan::OpCode::Subtract:
#pragma omp simd
      for (int l = begin; l < end; ++l) dst[l] = a(l) - b(l);
      break;
    case plan::OpCode::Multiply:
#pragma omp simd
      for (int l = begin; l < end; ++l) dst[l] = a(l) * b(l);
      break;
    case plan::OpCode::Divide:
#pragma omp simd
      for (int l = begin; l < end; ++l) dst[l] = a(l) / b(l);
      break;
    default:
      break;  // prepare_code fuses these four only
  }
}

/// The whole block in one loop, or run by run when an operand is a field at i.
template <class A, class B>
[[gnu::always_inline]] inline void fused_over_block(plan::OpCode op, double* dst, A a, B b,
                                                    const PairBlock& block) {
  if constexpr (A::kPerRun || B::kPerRun) {
    for (int r = 0; r < block.run_count; ++r) {
      const std::uint32_t i = block.run_particle[r];
      fused_binary(op, dst, a.at_particle(i), b.at_particle(i), block.run_start[r],
                   block.run_start[r + 1]);
    }
  } else {
    fused_binary(op, dst, a, b, 0, block.lanes);
  }
}

template <class A>
[[gnu::always_inline]] inline void fused_with_b(plan::OpCode op, double* dst, A a,
                                                OperandSource source, const double* field,
                                                const double* reg, const PairBlock& block) {
  switch (source) {
    case OperandSource::Register:
      return fused_over_block(op, dst, a, FromRegister{reg}, block);
    case OperandSource::FieldAtI:
      return fused_over_block(op, dst, a, FieldAtI{field}, block);
    case OperandSource::FieldAtJ:
      return fused_over_block(op, dst, a, GatheredAtJ{field, block.neighbour}, block);
  }
}

/// Field pointers of a prepared pair stage: per instruction, what a load or a fused operand reads.
struct PairSources {
  std::vector<const double*> load;        ///< LoadField / LoadFieldJ
  std::vector<const double*> operand[2];  ///< fused operands a, b
  /// A pair distance: the position's components (prepared_code.hpp, PairDistance).
  std::vector<std::array<const double*, 3>> position;
};

/// The pair distance over the block (run by run: x_i is one value per run): r_c = x_i.c - x_j.c
/// into the component registers, |r| = sqrt(r_0 * r_0 + r_1 * r_1 + r_2 * r_2) into dst, the
/// operations (and so the rounding: no contraction, see CMakeLists.txt) of the unfused chain.
template <int D>
[[gnu::always_inline]] inline void pair_distance(const std::array<const double*, 3>& x,
                                                 double* const* component, double* dst,
                                                 const PairBlock& block) {
  const std::uint32_t* neighbour = block.neighbour;
  for (int r = 0; r < block.run_count; ++r) {
    const std::uint32_t i = block.run_particle[r];
    const double x0 = x[0][i];
    const double x1 = D >= 2 ? x[1][i] : 0.0;
    const double x2 = D == 3 ? x[2][i] : 0.0;
#pragma omp simd
    for (int l = block.run_start[r]; l < block.run_start[r + 1]; ++l) {
      const std::uint32_t j = neighbour[l];
      const double r0 = x0 - x[0][j];
      double squared = r0 * r0;
      component[0][l] = r0;
      if constexpr (D >= 2) {
        const double r1 = x1 - x[1][j];
        squared = squared + r1 * r1;
        component[1][l] = r1;
      }
      if constexpr (D == 3) {
        const double r2 = x2 - x[2][j];
        squared = squared + r2 * r2;
        component[2][l] = r2;
      }
      dst[l] = std::sqrt(squared);
    }
  }
}

SEICHE_SIMD_CLONES void run_pair_distance(const plan::Instruction& in, int dimension,
                                          const std::array<const double*, 3>& x,
                                          RegisterBlock& registers, const PairBlock& block) {
  double* const component[3] = {registers[in.a], registers[in.b], registers[in.c]};
  double* dst = registers[in.dst];
  if (dimension == 1)
    pair_distance<1>(x, component, dst, block);
  else if (dimension == 2)
    pair_distance<2>(x, component, dst, block);
  else
    pair_distance<3>(x, component, dst, block);
}

SEICHE_SIMD_CLONES void run_fused(const plan::Instruction& in, const FusedOperands& fused,
                                  const double* field_a, const double* field_b,
                                  RegisterBlock& registers, const PairBlock& block) {
  double* dst = registers[in.dst];
  // A field operand's register slot is not renumbered: only a register operand names a register.
  const double* reg_b = fused.source[1] == OperandSource::Register ? registers[in.b] : nullptr;
  switch (fused.source[0]) {
    case OperandSource::Register:
      return fused_with_b(in.op, dst, FromRegister{registers[in.a]}, fused.source[1], field_b,
                          reg_b, block);
    case OperandSource::FieldAtI:
      return fused_with_b(in.op, dst, FieldAtI{field_a}, fused.source[1], field_b, reg_b, block);
    case OperandSource::FieldAtJ:
      return fused_with_b(in.op, dst, GatheredAtJ{field_a, block.neighbour}, fused.source[1],
                          field_b, reg_b, block);
  }
}

/// dst[l] = field[j of lane l]: a field read at j by several instructions, loaded once per block.
SEICHE_SIMD_CLONES void gather_at_j(double* dst, const double* field,
                                    const std::uint32_t* neighbour, int lanes) {
#pragma omp simd
  for (int l = 0; l < lanes; ++l) dst[l] = field[neighbour[l]];
}

void run_pair_block(const PreparedCode& prepared, const PairSources& sources,
                    const StageContext& context, RegisterBlock& registers, const PairBlock& block) {
  using plan::OpCode;
  const int dimension = context.store.dimension();
  const int lanes = block.lanes;
  double kernel_output[kBlockLanes];
  const std::vector<plan::Instruction>& code = prepared.block_code;
  for (std::size_t k = 0; k < code.size(); ++k) {
    const plan::Instruction& in = code[k];
    const bool kernel = in.op == OpCode::KernelValue || in.op == OpCode::KernelGradientFactor;
    if (prepared.fused[k].distance_dimension > 0) {
      run_pair_distance(in, prepared.fused[k].distance_dimension, sources.position[k], registers,
                        block);
      continue;
    }
    if (prepared.fused[k].any() && !kernel) {
      run_fused(in, prepared.fused[k], sources.operand[0][k], sources.operand[1][k], registers,
                block);
      continue;
    }
    if (run_arithmetic(in, registers, lanes)) continue;
    double* dst = registers[in.dst];
    switch (in.op) {
      case OpCode::LoadField: {
        const double* source = sources.load[k];
        for (int r = 0; r < block.run_count; ++r)
          std::fill(dst + block.run_start[r], dst + block.run_start[r + 1],
                    source[block.run_particle[r]]);
        break;
      }
      case OpCode::LoadFieldJ: {
        gather_at_j(dst, sources.load[k], block.neighbour, lanes);
        break;
      }
      case OpCode::LoadId: {
        const std::uint64_t* ids = context.store.ids();
        for (int r = 0; r < block.run_count; ++r)
          std::fill(dst + block.run_start[r], dst + block.run_start[r + 1],
                    static_cast<double>(ids[block.run_particle[r]]));
        break;
      }
      case OpCode::KernelValue:
      case OpCode::KernelGradientFactor: {
        // The batch kernels need an output that overlaps neither input.
        const bool radius_at_i = prepared.fused[k].source[1] == OperandSource::FieldAtI;
        const bool aliased = in.dst == in.a || (in.dst == in.b && !radius_at_i);
        double* out = aliased ? kernel_output : dst;
        const bool value = in.op == OpCode::KernelValue;
        if (radius_at_i) {
          const double* radius = sources.operand[1][k];
          for (int r = 0; r < block.run_count; ++r) {
            const int start = block.run_start[r], count = block.run_start[r + 1] - start;
            const double radius_i = radius[block.run_particle[r]];
            if (value)
              kernel_values_at_radius(in.kernel, dimension, registers[in.a] + start, radius_i,
                                      out + start, count);
            else
              kernel_gradient_factors_at_radius(in.kernel, dimension, registers[in.a] + start,
                                                radius_i, out + start, count);
          }
        } else if (value) {
          kernel_values(in.kernel, dimension, registers[in.a], registers[in.b], out, lanes);
        } else {
          kernel_gradient_factors(in.kernel, dimension, registers[in.a], registers[in.b], out,
                                  lanes);
        }
        if (aliased) std::copy(out, out + lanes, dst);
        break;
      }
      case OpCode::Data1:
      case OpCode::Data2:
      case OpCode::Data3:
        run_data_call(in, registers, lanes, context, [&block](int lane) {
          int r = 0;  // the run holding the lane: only looked up on a failure
          while (block.run_start[r + 1] <= lane) ++r;
          return static_cast<std::size_t>(block.run_particle[r]);
        });
        break;
      default:  // uniform loads were hoisted by prepare_code
        break;
    }
  }
}

/// Adds each run's lane values to its particle's sums, in lane (= list) order: the running sum
/// stays in a register over the run, and up to kInterleaved stores are summed in the same loop so
/// that their addition chains overlap.
constexpr std::size_t kInterleaved = 4;

template <std::size_t Stores>
void accumulate_runs(const double* const* values, const PairBlock& block, double* const* sums) {
  for (int r = 0; r < block.run_count; ++r) {
    const std::uint32_t i = block.run_particle[r];
    double running[Stores];
    for (std::size_t s = 0; s < Stores; ++s) running[s] = sums[s][i];
    for (int l = block.run_start[r]; l < block.run_start[r + 1]; ++l)
      for (std::size_t s = 0; s < Stores; ++s) running[s] += values[s][l];
    for (std::size_t s = 0; s < Stores; ++s) sums[s][i] = running[s];
  }
}

void accumulate(const PreparedCode& prepared, RegisterBlock& registers, const PairBlock& block,
                double* const* sums) {
  const std::size_t store_count = prepared.store_registers.size();
  for (std::size_t first = 0; first < store_count; first += kInterleaved) {
    const std::size_t count = std::min(kInterleaved, store_count - first);
    const double* values[kInterleaved];
    for (std::size_t s = 0; s < count; ++s)
      values[s] = registers[prepared.store_registers[first + s]];
    double* const* group = sums + first;
    switch (count) {
      case 1:
        accumulate_runs<1>(values, block, group);
        break;
      case 2:
        accumulate_runs<2>(values, block, group);
        break;
      case 3:
        accumulate_runs<3>(values, block, group);
        break;
      default:
        accumulate_runs<4>(values, block, group);
        break;
    }
  }
}

/// Cuts the block of pairs [first, first + lanes) into runs; `i` is the particle of pair `first`
/// (advanced past particles whose pairs end before it).
void describe_block(const NeighbourList& list, std::uint64_t first, int lanes, std::size_t& i,
                    PairBlock& block) {
  block.neighbour = list.neighbours.data() + first;
  block.lanes = lanes;
  block.run_count = 0;
  const std::uint64_t last = first + static_cast<std::uint64_t>(lanes);
  std::uint64_t at = first;
  while (at < last) {
    while (list.offsets[i + 1] <= at) ++i;
    const std::uint64_t run_end = std::min<std::uint64_t>(list.offsets[i + 1], last);
    block.run_particle[block.run_count] = static_cast<std::uint32_t>(i);
    block.run_start[block.run_count++] = static_cast<int>(at - first);
    at = run_end;
  }
  block.run_start[block.run_count] = lanes;
}

/// The bytecode's chunk runner: one register block per thread; a chunk's pairs are cut into blocks
/// of kBlockLanes pairs (a block may span several particles i).
class BlockRunner {
 public:
  BlockRunner(const PreparedCode& prepared, const PairSources& sources,
              const StageContext& context, const NeighbourList& list)
      : prepared_(prepared), sources_(sources), context_(context), list_(list),
        registers_(prepared.register_count) {
    fill_uniforms(prepared, context, registers_);
  }

  void operator()(std::size_t begin, std::size_t end, double* const* sums) {
    for (std::size_t s = 0; s < prepared_.store_registers.size(); ++s)
      std::fill(sums[s] + begin, sums[s] + end, 0.0);
    const std::uint64_t pair_end = list_.offsets[end];
    std::size_t i = begin;
    for (std::uint64_t first = list_.offsets[begin]; first < pair_end; first += kBlockLanes) {
      const int lanes = static_cast<int>(std::min<std::uint64_t>(kBlockLanes, pair_end - first));
      describe_block(list_, first, lanes, i, block_);
      run_pair_block(prepared_, sources_, context_, registers_, block_);
      accumulate(prepared_, registers_, block_, sums);
    }
  }

 private:
  const PreparedCode& prepared_;
  const PairSources& sources_;
  const StageContext& context_;
  const NeighbourList& list_;
  RegisterBlock registers_;
  PairBlock block_;
};

}  // namespace

PairTargets pair_targets(const plan::Stage& stage, const PreparedCode& prepared,
                         StageContext& context, std::vector<std::vector<double>>& results) {
  if (context.neighbours == nullptr)
    throw std::logic_error("pair stage '" + stage.description + "' without neighbour lists");
  PairTargets targets;
  targets.list = context.neighbours;
  targets.set_begin = context.store.set_begin(stage.set);
  targets.set_end = context.store.set_end(stage.set);
  if (targets.list->particle_count() < targets.set_end)
    throw std::logic_error("pair stage '" + stage.description +
                           "': the neighbour lists do not cover its particle set");
  const std::size_t store_count = stage.stores.size();
  if (results.size() < store_count) results.resize(store_count);
  targets.field.resize(store_count);
  targets.fresh.assign(store_count, false);
  for (std::size_t s = 0; s < store_count; ++s) {
    const plan::Store& store = stage.stores[s];
    targets.field[s] = context.store.component(context.store_field[store.field], store.component);
    for (std::size_t k = 0; k < prepared.block_code.size(); ++k) {
      const plan::Instruction& in = prepared.block_code[k];
      const FusedOperands& fused = prepared.fused[k];
      const bool loads = (in.op == plan::OpCode::LoadField || in.op == plan::OpCode::LoadFieldJ) &&
                         in.field == store.field;
      const bool fuses = ((fused.source[0] != OperandSource::Register ||
                           fused.distance_dimension > 0) &&
                          fused.field[0] == store.field) ||
                         (fused.source[1] != OperandSource::Register &&
                          fused.field[1] == store.field);
      if (loads || fuses) targets.fresh[s] = true;
    }
    if (targets.fresh[s]) results[s].resize(targets.set_end - targets.set_begin);
  }
  return targets;
}

std::size_t balanced_start(const std::vector<std::uint64_t>& offsets, std::size_t set_begin,
                           std::size_t set_end, int part, int parts) {
  if (part == 0) return set_begin;
  if (part == parts) return set_end;
  const std::uint64_t first = offsets[set_begin], last = offsets[set_end];
  const std::uint64_t target =
      first + (last - first) * static_cast<std::uint64_t>(part) / static_cast<std::uint64_t>(parts);
  const auto at = std::lower_bound(offsets.begin() + static_cast<std::ptrdiff_t>(set_begin),
                                   offsets.begin() + static_cast<std::ptrdiff_t>(set_end), target);
  return static_cast<std::size_t>(at - offsets.begin());
}

void run_pair_stage(const plan::Stage& stage, const PreparedCode& prepared, StageContext& context,
                    std::vector<std::vector<double>>& results) {
  const PairTargets targets = pair_targets(stage, prepared, context, results);
  const NeighbourList& list = *targets.list;
  const std::size_t code_size = prepared.block_code.size();
  PairSources sources{std::vector<const double*>(code_size, nullptr),
                      {std::vector<const double*>(code_size, nullptr),
                       std::vector<const double*>(code_size, nullptr)},
                      std::vector<std::array<const double*, 3>>(code_size, {nullptr, nullptr, nullptr})};
  const auto field_array = [&](int field, int component) {
    return context.store.component(context.store_field[field], component);
  };
  for (std::size_t k = 0; k < code_size; ++k) {
    const plan::Instruction& in = prepared.block_code[k];
    if (in.op == plan::OpCode::LoadField || in.op == plan::OpCode::LoadFieldJ)
      sources.load[k] = field_array(in.field, in.component);
    for (int o = 0; o < 2; ++o)
      if (prepared.fused[k].source[o] != OperandSource::Register)
        sources.operand[o][k] =
            field_array(prepared.fused[k].field[o], prepared.fused[k].component[o]);
    for (int c = 0; c < prepared.fused[k].distance_dimension; ++c)
      sources.position[k][c] = field_array(prepared.fused[k].field[0], c);
  }
  const auto make_runner = [&] { return BlockRunner(prepared, sources, context, list); };
  run_pair_chunks(targets, context, results, make_runner);
}

}  // namespace seiche::exec
