#pragma once
// summary.json, what every report writes besides its own files and what
// report.html reads (html_report.h): the report's kind and title, its
// findings, flags, and sections listing figures, tables and data files. A
// report lives in its own folder, <run>/reports/<kind>/, and names its files
// relative to it.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace nefbm {

struct ReportFile {
  std::string file;     // relative to the report's folder
  std::string caption;  // says what is shown, with units
  int preview_rows = 20;  // tables: rows report.html shows
};

struct ReportSection {
  std::string title, text;
  std::vector<ReportFile> figures;  // .svg or .png
  std::vector<ReportFile> tables;   // .csv
  std::vector<ReportFile> data;     // .json and anything else for machines
};

struct ReportFlag {
  std::string level;  // "error", "warning" or "info"
  std::string text;
};

struct ReportSummary {
  std::string kind, title;
  std::vector<std::string> summary;  // the findings, a sentence each
  std::vector<ReportFlag> flags;
  std::vector<ReportSection> sections;
};

// Writes <dir>/summary.json atomically.
void write_summary(const std::string& dir, const ReportSummary& s);

// Why a parsed summary.json breaks the convention write_summary follows (its
// first problem, naming the field: "sections[0].figures: expected an array"),
// or nothing when it follows it. Members other than kind and title may be
// absent; a table's preview_rows is a whole number, 0 or more.
std::optional<std::string> summary_problem(const nlohmann::json& s);

}  // namespace nefbm
