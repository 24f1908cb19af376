#include "table_cache.h"

#include <chrono>

#include "build_identity.h"
#include "io/checked_file.h"
#include "sampling/alias_file.h"
#include "tables/table_file.h"

namespace nefbm {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Hash128 TableCache::table_key(const Material& m, const Channel& channel, Resolution res) {
  Hasher h;
  // The build's identity: a table's bytes are the model's and the builder's
  // code, which no format version follows (its alias maps' key holds it too).
  h.add(std::string_view("nefbm-table")).add(static_cast<uint64_t>(kTableFormatVersion)).add(build_identity());
  h.add(std::string_view(m.info().content_hash));
  h.add(static_cast<uint64_t>(channel.weight.samples().size()));
  for (const auto& [lambda, w] : channel.weight.samples()) h.add(lambda).add(w);
  h.add(static_cast<uint64_t>(res.m)).add(static_cast<uint64_t>(res.n)).add(static_cast<uint64_t>(res.r));
  return h.digest();
}

Hash128 TableCache::alias_key(const Hash128& table_key) {
  Hasher h;
  h.add(std::string_view("nefbm-alias")).add(static_cast<uint64_t>(kAliasFormatVersion));
  h.add(table_key.lo).add(table_key.hi);
  return h.digest();
}

std::string TableCache::path_for(const std::string& kind, const Hash128& key) const {
  return dir_ + "/" + kind + "/" + key.hex() + "." + kind;
}

TableArtifact TableCache::get(const Material& m, const Channel& channel, Resolution res, bool with_sampler) const {
  TableArtifact a;
  const Hash128 tkey = table_key(m, channel, res);
  const bool caching = !dir_.empty();
  if (caching) {
    require_trusted(dir_);
    a.table_path = path_for("table", tkey);
    const CheckedRead r = read_checked_file(a.table_path, "TABLE", kTableFormatVersion, tkey);
    if (r.payload) {
      if (auto t = parse_table(*r.payload); t && t->resolution() == res) {
        a.table = std::make_shared<const BrdfTable>(std::move(*t));
        a.table_cached = true;
      } else {
        a.notes += "corrupt table rebuilt: extents; ";
      }
    } else if (r.problem != "missing") {
      a.notes += a.table_path + ": table rebuilt: " + r.problem + "; ";
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (!a.table) {
    const ReferenceWeights w = m.weights_for(channel);
    a.table = std::make_shared<const BrdfTable>(std::move(build_tables(m, {w}, res).front()));
    if (caching) write_checked_file(a.table_path, "TABLE", kTableFormatVersion, serialize_table(*a.table), tkey);
  }
  if (with_sampler) {
    const Hash128 akey = alias_key(tkey);
    if (caching) {
      a.alias_path = path_for("alias", akey);
      const CheckedRead r = read_checked_file(a.alias_path, "ALIAS", kAliasFormatVersion, akey);
      if (r.payload) {
        auto rows = parse_alias_maps(*r.payload, *a.table);
        try {
          if (rows) {
            a.sampler = std::make_shared<const TableSampler>(*a.table, std::move(*rows));
            a.alias_cached = true;
          }
        } catch (const SamplerCheckError& e) {
          a.notes += std::string("corrupt alias maps rebuilt: ") + e.what() + "; ";
        }
        if (!rows) a.notes += "corrupt alias maps rebuilt: extents; ";
      } else if (r.problem != "missing") {
        a.notes += a.alias_path + ": alias maps rebuilt: " + r.problem + "; ";
      }
    }
    if (!a.sampler) {
      try {
        a.sampler = std::make_shared<const TableSampler>(*a.table);
      } catch (const SamplerCheckError& e) {
        // A cached table whose values no sampler can use was not what this
        // code wrote: rebuild it from the model, then its maps.
        if (!a.table_cached) throw;
        a.notes += std::string("corrupt table rebuilt: ") + e.what() + "; ";
        a.table = std::make_shared<const BrdfTable>(std::move(build_tables(m, {m.weights_for(channel)}, res).front()));
        a.table_cached = false;
        if (caching) write_checked_file(a.table_path, "TABLE", kTableFormatVersion, serialize_table(*a.table), tkey);
        a.sampler = std::make_shared<const TableSampler>(*a.table);
      }
      if (caching) write_checked_file(a.alias_path, "ALIAS", kAliasFormatVersion, serialize_alias_maps(*a.sampler), akey);
    }
  }
  if (!a.table_cached || (with_sampler && !a.alias_cached)) a.build_seconds = seconds_since(t0);
  return a;
}

}  // namespace nefbm
