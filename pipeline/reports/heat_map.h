#pragma once
// A grid of values as colours (viridis) with a colour bar, written as a PNG.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reports/plot_axis.h"

namespace nefbm {

// A labelled spot on a heat map, in grid units: (0, 0) is the top-left corner
// of cell (0, 0), (columns, rows) the bottom-right corner of the last.
struct HeatMapMark {
  double x, y;
  std::string label;
};

// Non-finite values, and values <= 0 on a log scale, are "no data" and left white.
struct HeatMap {
  std::string title;
  std::string value_label;  // the colour bar's, with units
  int columns = 0, rows = 0;
  std::vector<double> values;  // rows x columns, row-major, row 0 at the top
  Scale scale = Scale::linear;
  std::optional<std::pair<double, double>> range;  // else the data's extent
  int cell_pixels = 1;  // each cell drawn as a square of this many pixels a side
  bool disc = false;    // outline the inscribed disc (a projected hemisphere)
  std::vector<HeatMapMark> marks;
};

// An 8-bit RGB PNG: title, the map, the colour bar with its ticks. Atomic.
// Throws std::invalid_argument for an empty grid or values.size() != rows x
// columns, std::runtime_error naming the path if it cannot be written.
void write_heat_map_png(const std::string& path, const HeatMap& h);

}  // namespace nefbm
