// A token of input read as a number (parse_number), as the YAML, OBJ and
// geometry readers take it.

#include <cmath>

#include <gtest/gtest.h>

#include "util/number_text.h"

namespace nefbm {

TEST(NumberText, ATokenIsANumberWholeOrNot) {
  EXPECT_EQ(parse_number("2.5"), 2.5);
  EXPECT_EQ(parse_number("+2.5"), 2.5);
  EXPECT_EQ(parse_number("-1e3"), -1000.0);
  for (const char* bad : {"", "+", "abc", "2.5x", " 2", "2 ", "++2", "+-2", "1e-400"}) EXPECT_FALSE(parse_number(bad)) << bad;
  EXPECT_EQ(parse_number("1e400"), INFINITY);
  EXPECT_EQ(parse_number("-1e400"), -INFINITY);
  EXPECT_TRUE(std::isnan(*parse_number("nan")));
}

}  // namespace nefbm
