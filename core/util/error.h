#pragma once
// Errors that cross the library boundary. A user's bad input is an InputError
// (the CLI exits 2); anything else escaping the library is an internal error.

#include <stdexcept>
#include <string>

namespace nefbm {

// Where a piece of input came from. Lines and columns are 1-based; 0 means
// unknown (e.g. a file that could not be opened).
struct FileLocation {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:col", "file:line" or "file", as much as is known.
  std::string str() const;
};

// Input that breaks a rule. what() reads "file:line:col: field: message".
// A piece of input (a key, a value) quoted in a message: at most
// kMaxExcerptBytes of it, cut at a character boundary and marked "...". Only
// ever of a file that parsed as the kind of file expected (YamlField::
// expect_root): a file named by mistake (/etc/shadow as a scene) is never
// quoted. Control characters are shown as \xNN by InputError.
inline constexpr size_t kMaxExcerptBytes = 40;
std::string excerpt(const std::string& text);

class InputError : public std::runtime_error {
 public:
  InputError(FileLocation location, std::string field, const std::string& message);

  const FileLocation& location() const { return location_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

  // The same error with `note` after its message: what led to the input (the
  // scene line that names a bad mesh file).
  InputError with_note(const std::string& note) const { return InputError(location_, field_, message_ + note); }

 private:
  FileLocation location_;
  std::string field_;
  std::string message_;
};

}  // namespace nefbm
