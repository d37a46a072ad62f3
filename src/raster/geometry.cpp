// Argument checks shared by the raster functions.
#include "vc/raster/geometry.hpp"

#include <cstdlib>

#include "vc/core/error.hpp"

namespace vc::raster::detail {

void check_point(const char* op, const char* arg, Point p) {
  check_arg(std::abs(p.x) <= kMaxCoord && std::abs(p.y) <= kMaxCoord, op, arg,
            "coordinates must be within +-2^29");
}

void check_point(const char* op, const char* arg, PointF p) {
  check_arg(std::isfinite(p.x) && std::isfinite(p.y), op, arg, "coordinates must be finite");
  check_arg(std::abs(p.x) <= double(kMaxCoord) && std::abs(p.y) <= double(kMaxCoord), op, arg,
            "coordinates must be within +-2^29");
}

}  // namespace vc::raster::detail
