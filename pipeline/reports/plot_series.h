#pragma once
// What a plot draws: series of points in a fixed colour-blind-safe palette
// (Okabe and Ito), with their marks, dashes and error bars.

#include <string>
#include <vector>

namespace nefbm {

// Indices into the palette: blue, vermillion, bluish green, reddish purple,
// orange, sky blue, black, grey. Larger indices wrap around.
inline constexpr int kPaletteSize = 8;
inline constexpr int kBlack = 6;

enum class Marks { line, points, line_points };
enum class Dash { solid, dashed, dotted };

struct Series {
  std::string name;  // legend entry; "" for none. A series with no points still gets one (a key for a style)
  std::vector<double> x{}, y{};
  Marks marks = Marks::line;
  Dash dash = Dash::solid;
  int colour = -1;  // palette index; -1: the series' position in the plot
  // Optional y error bars from y - err_low to y + err_high, one value a point;
  // err_high empty with err_low given: symmetric.
  std::vector<double> err_low{}, err_high{};
};

}  // namespace nefbm
