#pragma once
// Little helpers to write and read a cache payload's fixed-size fields and
// arrays in this machine's byte order (the checked header names the format;
// a payload that does not fit is refused by its parser, never trusted).

#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace nefbm {

class PayloadWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void put_array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

// Each get returns false, reading nothing, when the payload has too few bytes left.
class PayloadReader {
 public:
  explicit PayloadReader(const std::string& s) : s_(s) {}
  template <class T>
  bool get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (sizeof v > s_.size() - pos_) return false;
    std::memcpy(&v, s_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return true;
  }
  template <class T>
  bool get_array(std::vector<T>& v, size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (n > (s_.size() - pos_) / sizeof(T)) return false;
    v.resize(n);
    std::memcpy(v.data(), s_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return true;
  }
  bool done() const { return pos_ == s_.size(); }

 private:
  const std::string& s_;
  size_t pos_ = 0;
};

}  // namespace nefbm
