#include "tables/resolution.h"

#include <charconv>

namespace nefbm {

std::string Resolution::str() const {
  return std::to_string(m) + "x" + std::to_string(n) + "x" + std::to_string(r);
}

std::optional<Resolution> parse_resolution(const std::string& text) {
  int v[3];
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int i = 0; i < 3; ++i) {
    const auto [ptr, ec] = std::from_chars(p, end, v[i]);
    if (ec != std::errc() || v[i] < 1 || v[i] > kMaxResolutionExtent) return std::nullopt;
    p = ptr;
    if (i < 2) {
      if (p == end || (*p != 'x' && *p != 'X')) return std::nullopt;
      ++p;
    }
  }
  if (p != end) return std::nullopt;
  return Resolution{v[0], v[1], v[2]};
}

}  // namespace nefbm
