#include "reports/report_summary.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/temp_files.h"

namespace nefbm {

using json = nlohmann::json;

TEST(ReportSummary, WhatWriteSummaryWritesFollowsTheConvention) {
  test::TempDir d("report_summary");
  ReportSummary s;
  s.kind = "energy";
  s.title = "Energy";
  s.summary = {"One finding."};
  s.flags = {{"warning", "Look here."}};
  s.sections = {{"A part", "Text.", {{"a.svg", "A plot.", 20}}, {{"t.csv", "A table.", 5}}, {{"t.json", "Data.", 20}}}};
  write_summary(d.path, s);
  const json j = json::parse(test::read_bytes(d.path + "/summary.json"));
  EXPECT_EQ(summary_problem(j), std::nullopt);
  EXPECT_EQ(j["sections"][0]["tables"][0]["preview_rows"], 5);
  EXPECT_FALSE(j["sections"][0]["figures"][0].contains("preview_rows"));
}

TEST(ReportSummary, TheFirstProblemNamesItsField) {
  EXPECT_EQ(summary_problem(json::array()), "not a JSON object");
  EXPECT_EQ(summary_problem(json{{"kind", "k"}, {"title", 3}}), "title: expected a string");
  EXPECT_EQ(summary_problem(json{{"kind", "k"}, {"summary", {"a", 1}}}), "summary[1]: expected a string");
  EXPECT_EQ(summary_problem(json{{"kind", "k"}, {"flags", {{{"level", "info"}}}}}), "flags[0].text: missing");
  EXPECT_EQ(summary_problem(json::parse(R"({"sections": [{"figures": {}}]})")), "sections[0].figures: expected an array");
  EXPECT_EQ(summary_problem(json::parse(R"({"sections": [{"tables": [{"file": "t.csv", "preview_rows": -1}]}]})")),
            "sections[0].tables[0].preview_rows: expected a whole number, 0 or more");
  EXPECT_EQ(summary_problem(json::object()), std::nullopt);  // every member is optional
}

}  // namespace nefbm
