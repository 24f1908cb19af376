#include "reports/csv.h"

#include <gtest/gtest.h>

namespace nefbm {

using Rows = std::vector<std::vector<std::string>>;

TEST(Csv, QuotedFieldsHoldCommasQuotesAndLineBreaks) {
  EXPECT_EQ(parse_csv("a,b\n\"x, y\",\"say \"\"hi\"\"\"\n\"two\nlines\",\n"),
            (Rows{{"a", "b"}, {"x, y", "say \"hi\""}, {"two\nlines", ""}}));
}

TEST(Csv, AnyLineEndAndALastLineWithoutOne) {
  EXPECT_EQ(parse_csv("a,b\r\n1,2\r3,4"), (Rows{{"a", "b"}, {"1", "2"}, {"3", "4"}}));
  EXPECT_EQ(parse_csv(""), Rows{});
  EXPECT_EQ(parse_csv("a\n\nb\n"), (Rows{{"a"}, {""}, {"b"}}));
}

}  // namespace nefbm
