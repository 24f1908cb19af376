#pragma once
// The SVG elements the plots are made of: the document's opening, text, lines,
// markers, a series' stroke, the legend and clipped polyline paths.
// Coordinates are in px, written to a tenth; text is escaped (xml_escape).
// The document has width/height and a viewBox, generic sans-serif fonts and
// no external references.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "reports/plot_series.h"
#include "reports/polyline.h"

namespace nefbm {

// The palette's colour at `index` (wrapping), as #RRGGBB.
const char* palette(int index);

// A coordinate in px, to a tenth; callers pass finite values only.
std::string px(double v);

// Width of `s` in px at font size `size`: a sans-serif glyph averages ~0.58 em.
double text_width(std::string_view s, double size);

// The XML prolog, the <svg> element's opening and a white background.
std::string svg_open(int width, int height);
std::string svg_text(double x, double y, std::string_view s, const std::string& attrs);
std::string svg_line(Point a, Point b, const std::string& attrs);
// A bold title centred at the top; "" for an empty title.
std::string svg_title(const std::string& title, int width);

// A series' palette index: its own colour, else its position in the plot.
int series_colour(const Series& s, size_t index);
// A series' line attributes; one coloured by its position past the palette's
// end gets a dash of its own (dashed for the second eight, dotted for the
// third), so that no two lines of a plot look alike.
std::string stroke_attrs(const Series& s, size_t index, const char* colour);
// One marker, for points and the legend.
std::string marker(Point p, const char* colour);

// The legend box's size in px (0 when no series has a name), and the box with
// its top-left corner at (x, y).
double legend_width(const std::vector<Series>& series);
double legend_height(const std::vector<Series>& series);
std::string legend(const std::vector<Series>& series, double x, double y);

// An SVG path's data through points, broken at nullopt; each segment clipped
// to the rectangle, each unbroken run simplified to within a quarter pixel.
class SvgPathBuilder {
 public:
  explicit SvgPathBuilder(Rect r) : r_(r) {}
  void point(std::optional<Point> p);
  std::string d();  // "" when nothing was visible

 private:
  void flush();
  Rect r_;
  std::optional<Point> last_;
  std::vector<Point> run_;
  std::string d_;
};

}  // namespace nefbm
