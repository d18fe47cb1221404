// The only file that includes Clipper (Angus Johnson's polygon clipping, 6.4).
#include "sceam/polygon/polygon_ops.hpp"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace sceam {
namespace {

// Clipper works on integers; 10 µm keeps every plan within its fast 30-bit range
// up to ±10 km, the service's pose limit.
constexpr double kUnitsPerMetre = 1e5;

ClipperLib::Path ToPath(const Ring& ring) {
  ClipperLib::Path path;
  path.reserve(ring.size());
  for (const Point2& p : ring) {
    path.emplace_back(static_cast<ClipperLib::cInt>(std::llround(p.x() * kUnitsPerMetre)),
                      static_cast<ClipperLib::cInt>(std::llround(p.y() * kUnitsPerMetre)));
  }
  return path;
}

ClipperLib::Paths ToPaths(const MultiPolygon& polygons) {
  ClipperLib::Paths paths;
  for (const Polygon& polygon : polygons) {
    paths.push_back(ToPath(polygon.outer));
    for (const Ring& hole : polygon.holes) paths.push_back(ToPath(hole));
  }
  return paths;
}

Ring ToRing(const ClipperLib::Path& path) {
  Ring ring;
  ring.reserve(path.size());
  for (const ClipperLib::IntPoint& p : path) {
    ring.emplace_back(static_cast<double>(p.X) / kUnitsPerMetre,
                      static_cast<double>(p.Y) / kUnitsPerMetre);
  }
  return ring;
}

// Outer contours at even depths of the tree, their holes as direct children; islands
// inside holes are outer contours again.
void CollectPolygons(const ClipperLib::PolyNode& node, MultiPolygon& out) {
  for (const ClipperLib::PolyNode* outer : node.Childs) {
    Polygon polygon{ToRing(outer->Contour), {}};
    for (const ClipperLib::PolyNode* hole : outer->Childs) {
      polygon.holes.push_back(ToRing(hole->Contour));
      CollectPolygons(*hole, out);
    }
    out.push_back(std::move(polygon));
  }
}

MultiPolygon FromTree(const ClipperLib::PolyTree& tree) {
  MultiPolygon out;
  CollectPolygons(tree, out);
  OrientRings(out);
  return out;
}

// A single outer contour with its holes, from Clipper's flat output; none unless exactly
// one outer came out. The rings keep Clipper's order, which is also the order of the holes
// in its tree output, so both give the same polygon.
std::optional<MultiPolygon> SingleOuterFromPaths(const ClipperLib::Paths& rings) {
  std::optional<std::size_t> outer;
  for (std::size_t i = 0; i < rings.size(); ++i) {
    if (rings[i].size() < 3 || !ClipperLib::Orientation(rings[i])) continue;
    if (outer) return std::nullopt;
    outer = i;
  }
  if (!outer) return std::nullopt;
  MultiPolygon out{Polygon{ToRing(rings[*outer]), {}}};
  for (std::size_t i = 0; i < rings.size(); ++i) {
    if (i != *outer && rings[i].size() >= 3) out.front().holes.push_back(ToRing(rings[i]));
  }
  OrientRings(out);
  return out;
}

MultiPolygon UnionOfPaths(const ClipperLib::Paths& paths) {
  ClipperLib::Clipper clipper;
  clipper.StrictlySimple(true);
  clipper.AddPaths(paths, ClipperLib::ptSubject, true);
  // Building the tree, Clipper looks for the owner of every ring a split creates among all
  // rings (FixupFirstLefts), which is quadratic: 26 s for a SLAM image whose free space has
  // 2,581 clutter islands (ipa lab_b). One outer contour in, and usually out, needs no tree: every
  // other ring is its hole.
  const auto outers = std::count_if(paths.begin(), paths.end(), [](const ClipperLib::Path& path) {
    return path.size() >= 3 && ClipperLib::Orientation(path);
  });
  if (outers == 1) {
    ClipperLib::Paths rings;
    clipper.Execute(ClipperLib::ctUnion, rings, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    if (std::optional<MultiPolygon> single = SingleOuterFromPaths(rings)) return *single;
  }
  ClipperLib::PolyTree tree;
  clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return FromTree(tree);
}

}  // namespace

MultiPolygon Buffer(const MultiPolygon& polygons, double distance_m) {
  if (distance_m == 0.0) return Normalize(polygons);
  // Shapely's default of 16 segments per quarter circle, as an arc tolerance.
  const double arc_tolerance =
      std::abs(distance_m) * (1.0 - std::cos(std::numbers::pi / 32.0)) * kUnitsPerMetre;
  ClipperLib::ClipperOffset offset(2.0, arc_tolerance);
  // Offsetting the normalised input makes the result independent of ring orientation.
  MultiPolygon oriented = Normalize(polygons);
  offset.AddPaths(ToPaths(oriented), ClipperLib::jtRound, ClipperLib::etClosedPolygon);
  ClipperLib::Paths result;
  offset.Execute(result, distance_m * kUnitsPerMetre);
  return UnionOfPaths(result);
}

MultiPolygon Union(const MultiPolygon& a, const MultiPolygon& b) {
  ClipperLib::Paths paths = ToPaths(a);
  ClipperLib::Paths more = ToPaths(b);
  paths.insert(paths.end(), more.begin(), more.end());
  return UnionOfPaths(paths);
}

MultiPolygon Normalize(const MultiPolygon& polygons) {
  // Holes must subtract under the non-zero rule, so orient before handing them over.
  MultiPolygon oriented = polygons;
  OrientRings(oriented);
  return UnionOfPaths(ToPaths(oriented));
}

}  // namespace sceam
