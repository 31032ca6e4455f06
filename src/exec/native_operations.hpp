#pragma once
/// \file
/// \brief What the native backend's code writers share (native_source.cpp and its companions
/// for pair stages, native_pointwise_source.cpp for pointwise ones): the C++ text of an opcode,
/// the functions' first lines.
#include <optional>
#include <string>
#include <vector>

#include "native_source.hpp"
#include "prepared_code.hpp"
#include "seiche/expr/plan.hpp"

namespace seiche::exec {

/// `prefix` followed by a number (v12, fi3, u7).
std::string numbered(const char* prefix, std::size_t number);

/// The C++ text of an arithmetic or function opcode applied to operand texts, with the meaning
/// of arithmetic.cpp (S:: names seiche::plan::scalar); nullopt for loads, kernel ops and data
/// calls.
std::optional<std::string> operation_text(plan::OpCode op, const std::vector<std::string>& operands);

/// A generated function's first lines: f<k> = field[k] for every binding, then u<reg> =
/// uniform[reg] for the prepared code's constants and scalar loads.
std::string binding_prologue(const NativeBindings& bindings, const PreparedCode& prepared);

}  // namespace seiche::exec
