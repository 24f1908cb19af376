#pragma once
// An SVG file inlined into an HTML page: its <svg> element alone, with ids of
// its own.

#include <optional>
#include <string>

namespace nefbm {

// The <svg> element of an SVG file, without the XML prolog, doctype or
// comments around it; nothing when the file has no <svg> element.
std::optional<std::string> svg_element(const std::string& text);

// Prefixes every id an SVG defines, and every reference to one (url(#id),
// href="#id"), so that inlined figures never share an id: two plots that
// both name their clip path "clip" would otherwise both use the first one.
std::string prefix_ids(const std::string& svg, const std::string& prefix);

}  // namespace nefbm
