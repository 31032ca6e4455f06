#pragma once
/// \file
/// \brief The names of the expression language that no parameter, input, field or <let> may
/// take: the built-ins (x, id, t, dt), the operators, and the wall-image terms with the field
/// names their `_j` forms would shadow (docs/case-format.md, "Names"). One list, used by the case
/// reader and by the compiler.
#include <string>

namespace seiche {

/// Why `name` is reserved by the expression language ("" when it is not). muparser's own
/// functions and constants are not in this list: the case reader asks muparser for those.
std::string reserved_name_reason(const std::string& name);

}  // namespace seiche
