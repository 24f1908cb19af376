#include "reports/report_table.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/temp_files.h"

namespace nefbm {

TEST(ReportTable, WritesTheCsvAndItsRowsAsTypedJson) {
  test::TempDir d("report_table");
  const std::string csv = "material,name,n,x,empty\n0221,\"Red Dirt, dry\",3,0.5,\n";
  write_table(d.path, "t", csv, {"material", "name"});
  EXPECT_EQ(test::read_bytes(d.path + "/t.csv"), csv);
  const nlohmann::json rows = nlohmann::json::parse(test::read_bytes(d.path + "/t.json"));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0]["material"], "0221");  // a text column keeps its leading zero
  EXPECT_EQ(rows[0]["name"], "Red Dirt, dry");
  EXPECT_TRUE(rows[0]["n"].is_number_integer());
  EXPECT_DOUBLE_EQ(rows[0]["x"].get<double>(), 0.5);
  EXPECT_TRUE(rows[0]["empty"].is_null());
}

}  // namespace nefbm
