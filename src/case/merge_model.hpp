#pragma once
/// \file
/// \brief A case that uses a model is read as the one case the two files stand for: the model's
/// elements and the case's are copied into one <case> element (each copy keeps its file
/// position), in the order docs/models.md states, and the reader then builds the Model from it as
/// from a case that holds everything itself.
#include <string>

#include "case_context.hpp"

namespace seiche::case_reader {

/// Copies `case_root` and `model_root` (both structurally checked) into a new <case> root of
/// `merged` and returns it. What a case with a model may not hold (its own equations, integrator
/// or <sph>) is reported, as are model-only and case-only elements in the wrong file.
/// `model_label` names the model in messages ("model 'shallow_water_2d' (models/...xml)").
const Element* merge_case_with_model(const Element* case_root, const Element* model_root,
                                     const std::string& model_label,
                                     tinyxml2::XMLDocument& merged, CaseContext& context);

}  // namespace seiche::case_reader
