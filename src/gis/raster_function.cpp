#include "seiche/gis/raster_function.hpp"

namespace seiche::gis {
namespace {

class RasterFunction final : public DataFunction {
 public:
  RasterFunction(std::string name, std::shared_ptr<const Raster> raster)
      : name_(std::move(name)), raster_(std::move(raster)) {}

  std::vector<Argument> arguments() const override { return {{"a 2D position", 2}}; }

  void evaluate(const double* const* components, int lanes, double* result) const override {
    const RasterGrid& grid = raster_->grid();
    for (int l = 0; l < lanes; ++l) result[l] = sample_grid(grid, components[0][l], components[1][l]).value;
  }

  std::string why_undefined(const double* components) const override {
    return raster_->why_no_value(raster_->sample(components[0], components[1]), components[0],
                                 components[1]);
  }

  std::string describe() const override {
    return "raster '" + name_ + "' (" + raster_->path() + ", band " +
           std::to_string(raster_->band()) + ")";
  }

 private:
  std::string name_;
  std::shared_ptr<const Raster> raster_;
};

}  // namespace

std::shared_ptr<const DataFunction> make_raster_function(const std::string& name,
                                                         std::shared_ptr<const Raster> raster) {
  return std::make_shared<RasterFunction>(name, std::move(raster));
}

}  // namespace seiche::gis
