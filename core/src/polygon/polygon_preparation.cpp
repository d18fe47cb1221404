#include "sceam/polygon/polygon_preparation.hpp"

#include "sceam/polygon/douglas_peucker.hpp"
#include "sceam/polygon/polygon_ops.hpp"

namespace sceam {

MultiPolygon PreparePolygon(const MultiPolygon& polygons, const PrepOptions& options) {
  MultiPolygon prepared = Buffer(polygons, options.buffer_m);
  if (options.simplify_tolerance_m > 0.0) {
    // Simplification can make a ring touch itself; normalising repairs that, as the
    // reference's buffer(0) does.
    prepared = Normalize(SimplifyPolygons(prepared, options.simplify_tolerance_m));
  }
  std::erase_if(prepared, [](const Polygon& polygon) { return Area(polygon) <= 0.0; });
  return prepared;
}

}  // namespace sceam
