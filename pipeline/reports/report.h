#pragma once
// What every report writes besides its own files: summary.json, the index
// report.html reads (pipeline/reports/html_report.h). A report lives in its
// own folder, <run>/reports/<kind>/, and names its files relative to it.

#include <set>
#include <string>
#include <vector>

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

// Writes a table as <dir>/<stem>.csv and, for machines that prefer it,
// <dir>/<stem>.json: an array with one object a row, keyed by the header.
// The columns in text_columns are text in the JSON (a catalog id 0221 is
// "0221", not 221); in the others an integer is an integer, any other number
// a number. An empty cell (a value that does not exist) is null. The CSV's
// cells may be double-quoted (no quotes inside).
void write_table(const std::string& dir, const std::string& stem, const std::string& csv,
                 const std::set<std::string>& text_columns);

// printf-style formatting into a std::string (for CSV rows and sentences).
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// "1 material", "3 materials": n and the noun, plural (with an s) unless n is 1.
std::string counted(unsigned long long n, const char* noun);

}  // namespace nefbm
