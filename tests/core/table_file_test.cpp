#include "sampling/alias_file.h"
#include "tables/table_file.h"

#include <cstring>

#include <gtest/gtest.h>

#include "support/tabulated.h"

namespace nefbm {

TEST(TableFile, TableAndAliasMapsRoundTrip) {
  const Material m = test::one_reference(FirstSurface::cauchy(0.05, 0.35));
  const BrdfTable t = test::tabulate(m, {6, 7, 8});
  const TableSampler s(t);
  const auto t2 = parse_table(serialize_table(t));
  ASSERT_TRUE(t2.has_value());
  EXPECT_EQ(t2->values(), t.values());
  EXPECT_EQ(t2->rho_d(), t.rho_d());
  auto rows = parse_alias_maps(serialize_alias_maps(s), *t2);
  ASSERT_TRUE(rows.has_value());
  const TableSampler s2(*t2, std::move(*rows));
  const Vec3 wr = direction(Degrees(20), Degrees(0)), wi = direction(Degrees(35), Degrees(160));
  EXPECT_EQ(s2.pdf(s2.receiver(wr), wi), s.pdf(s.receiver(wr), wi));
}

TEST(TableFile, RefusesPayloadsThatDoNotFit) {
  const Material m = test::one_reference(FirstSurface::cauchy(0.05, 0.35));
  const BrdfTable t = test::tabulate(m, {6, 7, 8});
  const TableSampler s(t);
  std::string p = serialize_table(t);
  EXPECT_FALSE(parse_table(p.substr(0, p.size() - 8)).has_value());
  EXPECT_FALSE(parse_table(p + "x").has_value());
  std::string bad_extent = p;
  bad_extent[0] = 0;  // m = 0
  EXPECT_FALSE(parse_table(bad_extent).has_value());
  std::string negative = p;
  const double minus = -1.0;
  std::memcpy(negative.data() + 12, &minus, 8);
  EXPECT_FALSE(parse_table(negative).has_value());
  const BrdfTable other = test::tabulate(m, {6, 7, 9});
  EXPECT_FALSE(parse_alias_maps(serialize_alias_maps(s), other).has_value());
  std::string a = serialize_alias_maps(s);
  EXPECT_FALSE(parse_alias_maps(a.substr(0, a.size() - 1), t).has_value());
}

}  // namespace nefbm
