#pragma once
/// \file
/// \brief A raster as a data function of the expression language: `name(x)` samples it at the
/// 2D position x (raster_grid.hpp), NaN where it has no value.
#include <memory>
#include <string>

#include "seiche/core/data_function.hpp"
#include "seiche/gis/raster.hpp"

namespace seiche::gis {

std::shared_ptr<const DataFunction> make_raster_function(const std::string& name,
                                                         std::shared_ptr<const Raster> raster);

}  // namespace seiche::gis
