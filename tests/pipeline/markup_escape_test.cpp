#include "reports/markup_escape.h"

#include <gtest/gtest.h>

namespace nefbm {

TEST(MarkupEscape, XmlAndHtmlEscapeTheSameFiveCharacters) {
  EXPECT_EQ(xml_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
  EXPECT_EQ(html_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(html_escape("&amp;"), "&amp;amp;");  // text, never markup: escaped again
}

// XML 1.0 allows no C0 control (SVG text is one line) and only valid UTF-8;
// the HTML rule leaves bytes as they are.
TEST(MarkupEscape, XmlRepairsControlsAndUtf8HtmlKeepsThem) {
  EXPECT_EQ(xml_escape("a\x01\tb\nc\xFF"), "a  b c\xEF\xBF\xBD");
  EXPECT_EQ(html_escape("a\x01\tb\nc"), "a\x01\tb\nc");
  EXPECT_EQ(xml_escape("\xC3\xA9"), "\xC3\xA9");
}

TEST(MarkupEscape, UrlPathKeepsUnreservedCharactersAndSlashes) {
  EXPECT_EQ(url_path("reports/catalog/contact sheet.png"), "reports/catalog/contact%20sheet.png");
  EXPECT_EQ(url_path("a#b?c&d\"e'f"), "a%23b%3Fc%26d%22e%27f");
  EXPECT_EQ(url_path("A-z_0.9~/x"), "A-z_0.9~/x");
  EXPECT_EQ(url_path("\xC3\xA9"), "%C3%A9");
}

}  // namespace nefbm
