#pragma once
// The paper's split of a tabulated BRDF: rho_d(theta_r) sampled by the
// cosine, the specular residual by the alias maps (TableSampler), each chosen
// with the share of its albedo at wr; the pdf is the exact mixture (1/sr).

#include <array>

#include "sampling/table_sampler.h"

namespace nefbm {

class SplitSampler {
 public:
  explicit SplitSampler(const TableSampler& specular) : specular_(&specular) {}

  // What sample() and pdf() calls at one wr share: the table's receiver and
  // the probability of the cosine (diffuse) branch there.
  struct Receiver {
    TableSampler::Receiver table;
    double diffuse = 0.0;
  };
  Receiver receiver(const TableSampler::Orientation& o) const;
  Receiver receiver(const Vec3& wr) const { return receiver(TableSampler::orientation(wr)); }

  // u[0] picks the branch (what is left of it goes on to the residual's row
  // choice); the residual reads u[1..3], the cosine branch u[2] and u[3]: the
  // pairs (u[0], u[1]) and (u[2], u[3]) are each stratified together under a
  // Sobol sampler (sampling/path_sampler.h), so each branch's direction comes
  // from one pair.
  SampledDirection sample(const Receiver& r, const std::array<double, 4>& u) const;
  double pdf(const Receiver& r, const TableSampler::Incident& wi) const;
  double pdf(const Receiver& r, const Vec3& wi) const { return pdf(r, TableSampler::incident(r.table.o, wi)); }

  const BrdfTable& table() const { return specular_->table(); }
  // The table's BRDF at (wr, wi), 1/sr: what this sampler's densities follow.
  double eval(const Vec3& wr, const Vec3& wi) const;

 private:
  const TableSampler* specular_;
};

}  // namespace nefbm
