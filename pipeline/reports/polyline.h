#pragma once
// Polylines in screen pixels: a segment clipped to a rectangle, and a run of
// points thinned to the ones its shape needs.

#include <optional>
#include <utility>
#include <vector>

namespace nefbm {

struct Point {
  double x, y;
};

struct Rect {
  double x0, y0, x1, y1;  // x0 <= x1, y0 <= y1
};

// The part of segment a-b inside r (Liang-Barsky), if any.
std::optional<std::pair<Point, Point>> clip(Point a, Point b, const Rect& r);

// The points of `line` that keep it within `tol` px of itself
// (Ramer-Douglas-Peucker); the first and last always stay.
std::vector<Point> simplify(const std::vector<Point>& line, double tol);

}  // namespace nefbm
