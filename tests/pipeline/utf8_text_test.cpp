#include "reports/utf8_text.h"

#include <gtest/gtest.h>

namespace nefbm {

TEST(Utf8Text, InvalidSequencesBecomeReplacementCharacters) {
  EXPECT_EQ(valid_utf8("ok \xC3\xA9 \xE2\x80\xA6 \xF0\x9F\x99\x82"), "ok \xC3\xA9 \xE2\x80\xA6 \xF0\x9F\x99\x82");
  EXPECT_EQ(valid_utf8("a\xFF" "b"), "a\xEF\xBF\xBD" "b");
  EXPECT_EQ(valid_utf8("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // overlong '/'
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
  EXPECT_EQ(valid_utf8("\xF4\x90\x80\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // past U+10FFFF
  EXPECT_EQ(valid_utf8("\xE2\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // truncated
  EXPECT_EQ(valid_utf8(""), "");
}

TEST(Utf8Text, CountsAndDropsWholeCodePoints) {
  EXPECT_EQ(code_point_count("a\xC3\xA9\xE2\x80\xA6\xF0\x9F\x99\x82"), 4u);
  EXPECT_EQ(code_point_count(""), 0u);
  std::string s = "a\xC3\xA9\xE2\x80\xA6";
  pop_code_point(s);
  EXPECT_EQ(s, "a\xC3\xA9");
  pop_code_point(s);
  EXPECT_EQ(s, "a");
  pop_code_point(s);
  EXPECT_EQ(s, "");
  pop_code_point(s);
  EXPECT_EQ(s, "");
}

}  // namespace nefbm
