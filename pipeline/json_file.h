#pragma once
// A JSON object read from one of the files nefbm writes and reads back
// (run.json, slurm/submit.json, the manifests), its fields read by type. The
// files may have been edited or damaged: a file that is not a JSON object, a
// required field missing, a field of the wrong type or out of range is an
// InputError naming the file, the field and the line its key is on (exit
// status 2), never a JSON library exception.

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "io/text_file.h"

namespace nefbm {

class JsonFile {
 public:
  // std::nullopt when nothing is at `path`; read as io/text_file.h reads
  // (a regular file, at most max_bytes).
  static std::optional<JsonFile> read(const std::string& path, size_t max_bytes = kMaxSpecFileBytes);
  // From text already read, `path` naming it in messages.
  JsonFile(const std::string& path, const std::string& text);

  const std::string& path() const { return path_; }
  bool has(const std::string& key) const { return root_.contains(key); }

  // The top-level field `key`. Without a fallback it is required; with one,
  // the fallback stands for a missing field (a present one must still have the type).
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  // An integer (no fraction, no exponent beyond it) in [lo, hi].
  int64_t integer(const std::string& key, int64_t lo, int64_t hi) const;
  int64_t integer(const std::string& key, int64_t lo, int64_t hi, int64_t fallback) const;
  // An array of objects, for the caller to read with the element helpers below.
  const nlohmann::json& array(const std::string& key) const;

  // A field of an object inside the file (an element of array(key)), named
  // in messages as field (e.g. "artifacts[3].status"), which starts with the
  // top-level key whose line the message gives.
  std::string string_in(const nlohmann::json& object, const std::string& key, const std::string& field,
                        const std::string& fallback) const;

  [[noreturn]] void fail(const std::string& key, const std::string& field, const std::string& message) const;

 private:
  const nlohmann::json& field(const std::string& key) const;  // required
  std::string path_, text_;
  nlohmann::json root_;
};

}  // namespace nefbm
