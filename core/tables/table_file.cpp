#include "tables/table_file.h"

#include <cmath>
#include <cstring>

namespace nefbm {

namespace {

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void put_array(const std::vector<T>& v) {
    out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string out;
};

class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}
  template <class T>
  bool get(T& v) {
    if (pos_ + sizeof v > s_.size()) return false;
    std::memcpy(&v, s_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return true;
  }
  template <class T>
  bool get_array(std::vector<T>& v, size_t n) {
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

}  // namespace

std::string serialize_table(const BrdfTable& t) {
  Writer w;
  const Resolution& r = t.resolution();
  w.put(static_cast<uint32_t>(r.m));
  w.put(static_cast<uint32_t>(r.n));
  w.put(static_cast<uint32_t>(r.r));
  w.put_array(t.values());
  return w.out;
}

std::optional<BrdfTable> parse_table(const std::string& payload) {
  Reader r(payload);
  uint32_t m, n, q;
  if (!r.get(m) || !r.get(n) || !r.get(q) || m == 0 || n == 0 || q == 0 || m > 4096 || n > 4096 || q > 4096)
    return std::nullopt;
  const Resolution res{static_cast<int>(m), static_cast<int>(n), static_cast<int>(q)};
  std::vector<double> values;
  if (!r.get_array(values, res.cells()) || !r.done()) return std::nullopt;
  for (double v : values)
    if (!std::isfinite(v) || v < 0.0) return std::nullopt;
  return BrdfTable(res, std::move(values));
}

std::string serialize_alias_maps(const TableSampler& s) {
  Writer w;
  w.put(static_cast<uint32_t>(s.rows().size()));
  for (const AliasMap& a : s.rows()) {
    w.put(a.total());
    w.put(static_cast<uint32_t>(a.size()));
    w.put_array(a.bins());  // pmf() follows from them
  }
  return w.out;
}

std::optional<std::vector<AliasMap>> parse_alias_maps(const std::string& payload, const BrdfTable& table) {
  const Resolution& res = table.resolution();
  const size_t cells = static_cast<size_t>(res.n) * res.r;
  Reader r(payload);
  uint32_t rows;
  if (!r.get(rows) || rows != static_cast<uint32_t>(res.m)) return std::nullopt;
  std::vector<AliasMap> maps;
  try {
    for (uint32_t i = 0; i < rows; ++i) {
      double total;
      uint32_t n;
      if (!r.get(total) || !r.get(n) || n != cells) return std::nullopt;
      std::vector<uint64_t> bins;
      if (!r.get_array(bins, n)) return std::nullopt;
      maps.push_back(AliasMap::from_parts(std::move(bins), total));
    }
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
  if (!r.done()) return std::nullopt;
  return maps;
}

}  // namespace nefbm
