#include "reports/svg_inline.h"

#include <regex>
#include <set>

namespace nefbm {

std::string prefix_ids(const std::string& svg, const std::string& prefix) {
  static const std::regex id_attr(R"re(\sid=["']([^"']+)["'])re");
  std::set<std::string> ids;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), id_attr); it != std::sregex_iterator(); ++it)
    ids.insert((*it)[1].str());
  if (ids.empty()) return svg;
  static const std::regex ref(R"re((\sid=["']|href=["']#|url\(#)([^"')]+))re");
  std::string out;
  auto last = svg.cbegin();
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), ref); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out.append(last, m[0].first);
    out += ids.count(m[2].str()) ? m[1].str() + prefix + m[2].str() : m[0].str();
    last = m[0].second;
  }
  return out.append(last, svg.cend());
}

std::optional<std::string> svg_element(const std::string& text) {
  size_t start = 0;
  while ((start = text.find("<svg", start)) != std::string::npos) {
    const char next = start + 4 < text.size() ? text[start + 4] : '\0';
    if (next == '>' || next == '/' || next == ' ' || next == '\t' || next == '\n' || next == '\r') break;
    start += 4;
  }
  const size_t end = text.rfind("</svg>");
  if (start == std::string::npos || end == std::string::npos || end < start) return std::nullopt;
  return text.substr(start, end + 6 - start);
}

}  // namespace nefbm
