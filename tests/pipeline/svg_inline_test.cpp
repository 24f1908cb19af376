#include "reports/svg_inline.h"

#include <gtest/gtest.h>

namespace nefbm {

TEST(SvgInline, TheSvgElementWithoutPrologDoctypeOrComments) {
  const std::string file = "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<!-- <svgfoo> -->\n<svg width=\"1\"><g/></svg>\n<!-- end -->\n";
  EXPECT_EQ(svg_element(file), "<svg width=\"1\"><g/></svg>");
  EXPECT_FALSE(svg_element("<html></html>"));
  EXPECT_FALSE(svg_element("<svgx></svg>"));
}

TEST(SvgInline, PrefixesDefinedIdsAndTheirReferencesOnly) {
  const std::string svg = "<svg><clipPath id=\"clip\"/><g clip-path=\"url(#clip)\"/><use href=\"#clip\"/>"
                          "<use href=\"#elsewhere\"/></svg>";
  EXPECT_EQ(prefix_ids(svg, "fig1-"),
            "<svg><clipPath id=\"fig1-clip\"/><g clip-path=\"url(#fig1-clip)\"/><use href=\"#fig1-clip\"/>"
            "<use href=\"#elsewhere\"/></svg>");
  EXPECT_EQ(prefix_ids("<svg><g/></svg>", "p-"), "<svg><g/></svg>");
}

}  // namespace nefbm
