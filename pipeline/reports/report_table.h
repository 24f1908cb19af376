#pragma once
// A report's table, for people and for machines: a CSV file and the same rows
// as JSON.

#include <set>
#include <string>

namespace nefbm {

// Writes a table as <dir>/<stem>.csv and, for machines that prefer it,
// <dir>/<stem>.json: an array with one object a row, keyed by the header.
// The columns in text_columns are text in the JSON (a catalog id 0221 is
// "0221", not 221); in the others an integer is an integer, any other number
// a number. An empty cell (a value that does not exist) is null. The CSV is
// read as csv.h reads it. Both atomic.
void write_table(const std::string& dir, const std::string& stem, const std::string& csv,
                 const std::set<std::string>& text_columns);

}  // namespace nefbm
