#pragma once
// A run folder as report.html reads it: files that may be missing, and the
// paths of a manifest or a report, which must stay inside the folder.

#include <filesystem>
#include <optional>
#include <string>

namespace nefbm {

// A regular file's bytes, or nothing when it is missing or unreadable.
std::optional<std::string> read_file_if_present(const std::filesystem::path& p);

// When a file was last written, "YYYY-MM-DD HH:MM:SS UTC"; "" when that cannot be known.
std::string written_at(const std::filesystem::path& p);

// A manifest output's path relative to the run folder `dir` (generic form),
// if it lies inside it.
std::optional<std::string> inside_run(const std::filesystem::path& dir, const std::string& output);

// Whether a file name of a report's summary.json is relative and stays inside
// the report's folder (no "..").
bool inside_report(const std::string& file);

}  // namespace nefbm
