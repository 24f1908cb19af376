#include "reference_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <Eigen/Dense>
#include <ceres/ceres.h>

#include "model/albedo.h"
#include "model/material.h"
#include "util/error.h"
#include "util/number_text.h"

namespace nefbm {

const char* row_class_name(RowClass c) {
  switch (c) {
    case RowClass::near_zero_bistatic: return "near_zero_bistatic";
    case RowClass::specular: return "specular";
    case RowClass::other: return "other";
  }
  return "other";
}

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

// The angle between two unit vectors in degrees, by atan2 (accurate near 0).
double angle_deg(const Vec3& a, const Vec3& b) {
  const Vec3 c = cross(a, b);
  return std::atan2(std::sqrt(dot(c, c)), dot(a, b)) * kDeg;
}

}  // namespace

RowClass classify_row(const SignedGeometry& s) {
  const Vec3 wi = s.wi(), wr = s.wr();
  // The limits themselves belong to the class, whatever the rounding of the
  // directions (1e-9 deg).
  if (angle_deg(wi, wr) <= RowClassThresholds::max_bistatic_deg + 1e-9) return RowClass::near_zero_bistatic;
  const Vec3 mirror{-wi.x, -wi.y, wi.z};
  if (angle_deg(mirror, wr) <= RowClassThresholds::max_mirror_offset_deg + 1e-9) return RowClass::specular;
  return RowClass::other;
}

const std::vector<std::string>& fit_parameter_names() {
  static const std::vector<std::string> names{"n", "k", "rho_d", "rho_v", "tau", "omega", "B", "s"};
  return names;
}

namespace {

// Floors of the log-parametrized quantities, which the reader allows down to
// 0: the fit works with their logarithms, so it stops this close to 0.
constexpr double kMinValue = 1e-30;   // B, table f0, rho_d, rho_v (1/sr)
constexpr double kMinAngle = 1e-6;    // tau, Omega (deg)
constexpr double kMaxAngle = 1e4;
constexpr double kMinIndex = 1e-6;    // n
// Nominal standard error of log BRDF for a row without a sigma column (5%),
// divided by sqrt(weight); residuals are in these units.
constexpr double kNominalLogSigma = 0.05;
// Huber loss scale, in residual units: rows more than 3 sigma off count linearly.
constexpr double kHuberScale = 3.0;
// Smoothness of a table f0: a second difference of ln f0 of 0.5 between
// neighbouring nodes costs as much as a row 1 sigma off.
constexpr double kSmoothLogCurvature = 0.5;
// The DHR constraint holds A_j to the target within 0.1% (one residual unit).
constexpr double kDhrLogTolerance = 1e-3;

// Internal coordinates: the f0 shape (ln B, ln s, or ln f0 at each node), then
// ln rho_d, ln rho_v, ln tau, ln Omega, n, k.
struct Layout {
  FirstSurface::Form form;
  std::vector<double> nodes_deg;  // table form
  std::map<size_t, double> held;  // index -> value (fixed parameters, value space)
  double wavelength_um = 0.55;
  std::map<size_t, std::pair<double, double>> ranges;  // index -> [lo, hi], value space

  size_t shape_size() const { return form == FirstSurface::Form::table ? nodes_deg.size() : 2; }
  size_t size() const { return shape_size() + 6; }
  size_t index_of(const std::string& name) const {
    const size_t b = shape_size();
    if (name == "B") return 0;
    if (name == "s") return 1;
    if (name == "rho_d") return b;
    if (name == "rho_v") return b + 1;
    if (name == "tau") return b + 2;
    if (name == "omega") return b + 3;
    if (name == "n") return b + 4;
    return b + 5;  // k
  }
  std::string name_of(size_t i) const {
    const size_t b = shape_size();
    if (i < b) return form == FirstSurface::Form::table ? "f0@" + shortest_text(nodes_deg[i]) : (i == 0 ? "B" : "s");
    static const char* rest[] = {"rho_d", "rho_v", "tau", "omega", "n", "k"};
    return rest[i - b];
  }
  bool is_log(size_t i) const { return i < shape_size() + 4; }
  double value(const double* x, size_t i) const {
    if (auto h = held.find(i); h != held.end()) return h->second;
    return is_log(i) ? std::exp(x[i]) : x[i];
  }
  double internal(size_t i, double value) const {
    return is_log(i) ? std::log(std::max(value, i >= shape_size() + 2 ? kMinAngle : kMinValue)) : value;
  }

  // The parameters of x; a table f0 from nodes [lo, hi] only (all by
  // default): a row between two nodes sees only those two.
  ReferenceParams params(const double* x, size_t lo = 0, size_t hi = SIZE_MAX) const {
    ReferenceParams p;
    p.wavelength_um = wavelength_um;
    const size_t b = shape_size();
    if (form == FirstSurface::Form::table) {
      std::vector<std::pair<double, double>> samples;
      for (size_t i = lo; i < b && i <= hi; ++i) samples.emplace_back(nodes_deg[i], value(x, i));
      p.first_surface = FirstSurface::table(std::move(samples));
    } else if (form == FirstSurface::Form::gaussian) {
      p.first_surface = FirstSurface::gaussian(value(x, 0), value(x, 1));
    } else {
      p.first_surface = FirstSurface::cauchy(value(x, 0), value(x, 1));
    }
    p.rho_d = value(x, b);
    p.rho_v = value(x, b + 1);
    p.tau_deg = value(x, b + 2);
    p.omega_deg = value(x, b + 3);
    p.index = {value(x, b + 4), value(x, b + 5)};
    return p;
  }
};

struct Row {
  BrdfGeometry g;
  RowClass cls;
  double log_y;
  double inv_sigma;  // 1 / standard error of log y
};

// A parameter block of Ceres: x[first, first + size).
struct Block {
  size_t first, size;
};

// Table nodes one block each (a row touches two), the other parameters of the
// f0 shape one block, the remaining six one block.
std::vector<Block> blocks_of(const Layout& layout) {
  std::vector<Block> b;
  if (layout.form == FirstSurface::Form::table)
    for (size_t i = 0; i < layout.shape_size(); ++i) b.push_back({i, 1});
  else
    b.push_back({0, 2});
  b.push_back({layout.shape_size(), 6});
  return b;
}

// A cost over some blocks: `blocks` are those it is given, in order; the rest
// of x comes from `background` (and does not affect the value).
struct BlockCost {
  const Layout* layout;
  const std::vector<double>* background;
  std::vector<Block> blocks;
  size_t node_lo = 0, node_hi = SIZE_MAX;

  ReferenceParams params(double const* const* p) const {
    std::vector<double> x = *background;
    for (size_t j = 0; j < blocks.size(); ++j) std::copy(p[j], p[j] + blocks[j].size, x.begin() + blocks[j].first);
    return layout->params(x.data(), node_lo, node_hi);
  }
};

struct RowResidual : BlockCost {
  const Row* row;
  bool operator()(double const* const* p, double* r) const {
    const double m = Reference(params(p)).eval(row->g).total();
    if (!(m > 0) || !std::isfinite(m)) return false;
    r[0] = (std::log(m) - row->log_y) * row->inv_sigma;
    return true;
  }
};

// ln f0 at three neighbouring nodes, one block each.
struct SmoothResidual {
  double h0, h1;
  bool operator()(double const* const* v, double* r) const {
    const double curvature = ((v[2][0] - v[1][0]) / h1 - (v[1][0] - v[0][0]) / h0) * 0.5 * (h0 + h1);
    r[0] = curvature / kSmoothLogCurvature;
    return true;
  }
};

struct DhrResidual : BlockCost {
  double log_target, incidence_deg;
  bool operator()(double const* const* p, double* r) const {
    const double a = directional_albedo(Reference(params(p)), Degrees(incidence_deg)).total();
    if (!(a > 0) || !std::isfinite(a)) return false;
    r[0] = (std::log(a) - log_target) / kDhrLogTolerance;
    return true;
  }
};

// Nodes at quantiles of all rows' theta_N (each row, whatever its class,
// samples f0 at its theta_N; a specular scan samples the lobe's core), a first at 0 when the rows reach
// within 1 deg of it, none closer than 0.5 deg to the last: about one node for
// every three rows, between 4 and 16, always fewer than the rows.
std::vector<double> place_nodes(std::vector<double> theta_n, size_t rows) {
  std::sort(theta_n.begin(), theta_n.end());
  const size_t count = std::clamp<size_t>(rows / 3, 4, 32);
  std::vector<double> nodes;
  if (theta_n.front() <= 1.0) nodes.push_back(0.0);
  for (size_t q = 0; q < count; ++q) {
    const double at = theta_n[std::min(theta_n.size() - 1, q * (theta_n.size() - 1) / std::max<size_t>(count - 1, 1))];
    const double t = std::min(90.0, std::round(at * 100.0) / 100.0);
    if (nodes.empty() || t >= nodes.back() + 0.5) nodes.push_back(t);
  }
  while (nodes.size() >= rows && nodes.size() > 2) nodes.erase(nodes.end() - 2);
  return nodes;
}

// Linear least squares of y on x: (slope, intercept); nullopt when degenerate.
std::optional<std::pair<double, double>> line_fit(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  if (x.size() < 2) return std::nullopt;
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
  if (!(sxx > 0)) return std::nullopt;
  return std::make_pair(sxy / sxx, my - sxy / sxx * mx);
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1)))];
}

}  // namespace

namespace {

// Seeds (internal coordinates) from the model's closed forms. The floor
// rho_d + rho_vol from the low end of the rows away from the lobe; then every
// row of the chosen set gives f0 at its theta_N by inverting eq. 10:
// f0 = (y - rho_d - rho_vol) cos theta_i cos theta_r / (cos^2 theta_N R(beta)/R(0) SO),
// with SO at the row's own beta (the protocol's 6 deg bistatic angle is
// beta = 3 deg, where SO < 1). The near-zero-bistatic rows are that set when
// there are three or more (there SO is nearly 1 and the form reduces to
// f0 + rho_d + rho_v / cos theta_N); else all rows.
std::vector<double> seed(const Layout& layout, const std::vector<Row>& rows, const ReferenceFitOptions& o, double tau0,
                         double omega0) {
  std::vector<double> x(layout.size(), 0.0);
  const size_t b = layout.shape_size();
  auto held_or = [&](const std::string& name, double v) {
    const auto f = o.fixed.find(name);
    return f != o.fixed.end() ? f->second : v;
  };
  std::vector<double> far;
  for (const Row& r : rows)
    if (r.g.theta_n_deg > 20.0) far.push_back(std::exp(r.log_y));
  if (far.empty())
    for (const Row& r : rows) far.push_back(std::exp(r.log_y));
  const double floor = percentile(far, 0.2);
  x[b] = layout.internal(b, held_or("rho_d", 0.6 * floor));
  x[b + 1] = layout.internal(b + 1, held_or("rho_v", 0.2 * floor));
  x[b + 2] = layout.internal(b + 2, held_or("tau", tau0));
  x[b + 3] = layout.internal(b + 3, held_or("omega", omega0));
  x[b + 4] = held_or("n", 1.5);
  x[b + 5] = held_or("k", 0.0);
  for (auto& [i, v] : layout.held) x[i] = layout.internal(i, v);

  Layout floor_only = layout;
  std::vector<double> xf = x;
  const Reference base(floor_only.params(xf.data()));
  size_t nzb = 0;
  for (const Row& r : rows) nzb += r.cls == RowClass::near_zero_bistatic;
  std::vector<double> theta, log_f0;
  for (const Row& r : rows) {
    if (nzb >= 3 && r.cls != RowClass::near_zero_bistatic) continue;
    const BrdfTerms t = base.eval(r.g);
    const double y = std::exp(r.log_y);
    const double fs = std::max(y - t.diffuse - t.volumetric, 0.05 * y);
    const double f0 = fs * r.g.cos_i * r.g.cos_r / (std::max(r.g.cos2_n, 1e-12) * base.fresnel_so(r.g));
    // A parametric lobe is seeded from the rows the lobe dominates (the
    // others hold mostly the floor's noise); a table from every row.
    if (layout.form != FirstSurface::Form::table && fs < 0.5 * y) continue;
    theta.push_back(r.g.theta_n_deg);
    log_f0.push_back(std::log(std::max(f0, kMinValue)));
  }
  if (layout.form == FirstSurface::Form::table) {
    const auto& nodes = layout.nodes_deg;
    for (size_t k = 0; k < nodes.size(); ++k) {
      const double lo = k == 0 ? -1.0 : 0.5 * (nodes[k - 1] + nodes[k]);
      const double hi = k + 1 == nodes.size() ? 91.0 : 0.5 * (nodes[k] + nodes[k + 1]);
      double sum = 0, count = 0, nearest = 1e9, nearest_value = 0;
      for (size_t i = 0; i < theta.size(); ++i) {
        if (theta[i] >= lo && theta[i] < hi) sum += log_f0[i], count += 1;
        if (std::fabs(theta[i] - nodes[k]) < nearest) nearest = std::fabs(theta[i] - nodes[k]), nearest_value = log_f0[i];
      }
      x[k] = count > 0 ? sum / count : nearest_value;
    }
  } else {
    // ln(f0 cos^6) = ln(B / (4 pi s^2)) - tan^2 / s^2 (gaussian), and
    // f0^(-1/2) cos^(-3) = sqrt(4 pi / (B s^2)) (s^2 + tan^2) (cauchy): both
    // lines in tan^2 theta_N.
    std::vector<double> t2, yv;
    for (size_t i = 0; i < theta.size(); ++i) {
      const double c = std::cos(theta[i] / kDeg), t = std::tan(theta[i] / kDeg);
      if (c < 0.2) continue;
      t2.push_back(t * t);
      yv.push_back(layout.form == FirstSurface::Form::gaussian ? log_f0[i] + 6.0 * std::log(c)
                                                               : std::exp(-0.5 * log_f0[i]) / (c * c * c));
    }
    double bval = 0, sval = 0.3;
    const auto line = line_fit(t2, yv);
    if (log_f0.empty()) log_f0.push_back(*std::max_element(far.begin(), far.end()));
    if (layout.form == FirstSurface::Form::gaussian && line && line->first < 0) {
      sval = 1.0 / std::sqrt(-line->first);
      bval = 4.0 * M_PI * sval * sval * std::exp(line->second);
    } else if (layout.form == FirstSurface::Form::cauchy && line && line->first > 0 && line->second > 0) {
      sval = std::sqrt(line->second / line->first);
      bval = 4.0 * M_PI / (line->first * line->first * sval * sval);
    } else {
      bval = 4.0 * M_PI * sval * sval * std::exp(*std::max_element(log_f0.begin(), log_f0.end()));
    }
    sval = std::clamp(sval, 1e-3, 10.0);
    x[0] = layout.internal(0, held_or("B", bval));
    x[1] = layout.internal(1, held_or("s", sval));
  }
  for (auto& [i, v] : layout.held) x[i] = layout.internal(i, v);
  for (const auto& [i, r] : layout.ranges) x[i] = layout.internal(i, std::clamp(layout.value(x.data(), i), r.first, r.second));
  return x;
}

void set_bounds(ceres::Problem& problem, double* x, const std::vector<Block>& blocks, const Layout& layout) {
  const size_t b = layout.shape_size();
  auto bound = [&](size_t i, double lo, double hi) {
    for (const Block& k : blocks)
      if (i >= k.first && i < k.first + k.size && !problem.IsParameterBlockConstant(x + k.first)) {
        if (std::isfinite(lo)) problem.SetParameterLowerBound(x + k.first, static_cast<int>(i - k.first), lo);
        if (std::isfinite(hi)) problem.SetParameterUpperBound(x + k.first, static_cast<int>(i - k.first), hi);
      }
  };
  if (layout.form == FirstSurface::Form::table) {
    for (size_t i = 0; i < b; ++i) bound(i, std::log(kMinValue), std::log(MaterialBounds::max_value));
  } else {
    bound(0, std::log(kMinValue), std::log(MaterialBounds::max_value));
    bound(1, std::log(MaterialBounds::min_slope), std::log(MaterialBounds::max_slope));
  }
  bound(b, std::log(kMinValue), std::log(MaterialBounds::max_value));
  bound(b + 1, std::log(kMinValue), std::log(MaterialBounds::max_value));
  bound(b + 2, std::log(kMinAngle), std::log(kMaxAngle));
  bound(b + 3, std::log(kMinAngle), std::log(kMaxAngle));
  bound(b + 4, kMinIndex, HUGE_VAL);
  bound(b + 5, 0.0, HUGE_VAL);
  for (const auto& [i, r] : layout.ranges)
    bound(i, layout.is_log(i) ? std::log(std::max(r.first, 1e-300)) : r.first, layout.is_log(i) ? std::log(r.second) : r.second);
}

struct Solved {
  std::vector<double> x;
  int iterations = 0;
  double cost = 0;
  Eigen::MatrixXd covariance;  // over the free parameters, internal coordinates
  std::vector<size_t> free;
  std::vector<bool> undetermined;  // per free parameter
};

Solved solve(const Layout& layout, const std::vector<Row>& rows, std::vector<double> x, const ReferenceFitOptions& o,
             bool with_dhr, bool scale_covariance) {
  ceres::Problem problem;
  const std::vector<double> background = x;
  const std::vector<Block> blocks = blocks_of(layout);
  const size_t shape_blocks = blocks.size() - 1;
  auto ptr = [&](const Block& b) { return x.data() + b.first; };
  std::vector<double*> free_blocks;
  for (const Block& b : blocks) {
    problem.AddParameterBlock(ptr(b), static_cast<int>(b.size));
    std::vector<int> held;
    for (size_t i = 0; i < b.size; ++i)
      if (layout.held.count(b.first + i)) held.push_back(static_cast<int>(i));
    if (held.size() == b.size) {
      problem.SetParameterBlockConstant(ptr(b));
      continue;
    }
    if (!held.empty()) problem.SetManifold(ptr(b), new ceres::SubsetManifold(static_cast<int>(b.size), held));
    free_blocks.push_back(ptr(b));
  }
  set_bounds(problem, x.data(), blocks, layout);
  auto add = [&](auto* functor, ceres::LossFunction* loss, const ceres::NumericDiffOptions& diff) {
    using F = std::remove_pointer_t<decltype(functor)>;
    auto* cost = new ceres::DynamicNumericDiffCostFunction<F, ceres::CENTRAL>(functor, ceres::TAKE_OWNERSHIP, diff);
    std::vector<double*> ps;
    for (const Block& b : functor->blocks) cost->AddParameterBlock(static_cast<int>(b.size)), ps.push_back(ptr(b));
    cost->SetNumResiduals(1);
    problem.AddResidualBlock(cost, loss, ps);
  };
  const ceres::NumericDiffOptions fine;
  const auto& nodes = layout.nodes_deg;
  for (const Row& r : rows) {
    auto* f = new RowResidual{{&layout, &background, {}}, &r};
    if (layout.form == FirstSurface::Form::table) {
      size_t k = 0;
      while (k + 2 < nodes.size() && r.g.theta_n_deg >= nodes[k + 1]) ++k;
      f->node_lo = k;
      f->node_hi = std::min(k + 1, nodes.size() - 1);
      for (size_t i = f->node_lo; i <= f->node_hi; ++i) f->blocks.push_back(blocks[i]);
    } else {
      f->blocks.push_back(blocks[0]);
    }
    f->blocks.push_back(blocks[shape_blocks]);
    add(f, new ceres::HuberLoss(kHuberScale), fine);
  }
  if (layout.form == FirstSurface::Form::table)
    for (size_t k = 1; k + 1 < nodes.size(); ++k) {
      auto* cost = new ceres::DynamicNumericDiffCostFunction<SmoothResidual, ceres::CENTRAL>(
          new SmoothResidual{nodes[k] - nodes[k - 1], nodes[k + 1] - nodes[k]}, ceres::TAKE_OWNERSHIP, fine);
      for (int j = 0; j < 3; ++j) cost->AddParameterBlock(1);
      cost->SetNumResiduals(1);
      problem.AddResidualBlock(cost, nullptr, ptr(blocks[k - 1]), ptr(blocks[k]), ptr(blocks[k + 1]));
    }
  if (with_dhr) {
    // The albedo quadrature is accurate to about 1e-7 relative, so its
    // derivative takes steps far larger than that.
    ceres::NumericDiffOptions coarse;
    coarse.relative_step_size = 1e-3;
    add(new DhrResidual{{&layout, &background, blocks}, std::log(*o.dhr_target), o.dhr_incidence_deg}, nullptr, coarse);
  }

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.num_threads = 1;  // the same bytes on every machine
  options.max_num_iterations = 500;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  Solved out;
  out.x = x;
  out.iterations = static_cast<int>(summary.iterations.size());
  out.cost = summary.final_cost;
  for (size_t i = 0; i < layout.size(); ++i)
    if (!layout.held.count(i)) out.free.push_back(i);
  // Covariance (J^T J)^-1 of the plain least-squares residuals at the
  // solution, scaled by the reduced chi-square when the rows give no sigma.
  ceres::Problem::EvaluateOptions eo;
  eo.apply_loss_function = false;
  eo.parameter_blocks = free_blocks;  // columns: the free parameters in index order
  double cost = 0;
  ceres::CRSMatrix jac;
  std::vector<double> residuals;
  problem.Evaluate(eo, &cost, &residuals, nullptr, &jac);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(jac.num_rows, jac.num_cols);
  for (int r = 0; r < jac.num_rows; ++r)
    for (int q = jac.rows[r]; q < jac.rows[r + 1]; ++q) j(r, jac.cols[q]) = jac.values[q];
  const Eigen::MatrixXd jtj = j.transpose() * j;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jtj);
  const Eigen::VectorXd lambda = eig.eigenvalues();
  const double top = lambda.size() ? lambda.maxCoeff() : 0.0;
  out.undetermined.assign(out.free.size(), false);
  Eigen::MatrixXd inv = Eigen::MatrixXd::Zero(jtj.rows(), jtj.cols());
  for (int e = 0; e < lambda.size(); ++e) {
    const Eigen::VectorXd v = eig.eigenvectors().col(e);
    if (lambda(e) > 1e-12 * top && lambda(e) > 0) {
      inv += v * v.transpose() / lambda(e);
    } else {
      for (int i = 0; i < v.size(); ++i)
        if (std::fabs(v(i)) > 0.1) out.undetermined[i] = true;
    }
  }
  const double dof = static_cast<double>(rows.size()) - static_cast<double>(out.free.size());
  if (scale_covariance && dof > 0) inv *= std::max(2.0 * cost / dof, 1e-300);
  out.covariance = inv;
  return out;
}

double rms_log(const Layout& layout, const std::vector<Row>& rows, const double* x) {
  const Reference ref(layout.params(x));
  double sum = 0;
  for (const Row& r : rows) {
    const double d = std::log(ref.eval(r.g).total()) - r.log_y;
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(rows.size()));
}

}  // namespace

ReferenceFit fit_reference(const std::vector<MeasurementRow>& measured, double wavelength_um,
                           const ReferenceFitOptions& o, const std::string& where) {
  const std::string field = "rows at " + shortest_text(wavelength_um) + " um";
  std::vector<Row> rows;
  bool all_sigma = true;
  for (const MeasurementRow& m : measured) {
    const SignedGeometry sg{Degrees(m.theta_i), Degrees(m.theta_r), Degrees(m.phi)};
    const BrdfGeometry g = BrdfGeometry::from_directions(sg.wi(), sg.wr());
    if (!g.valid) throw InputError({where, m.line, 0}, "theta_i/theta_r", "a direction on the horizon: the model's BRDF is 0 there");
    const double log_sigma = m.sigma > 0 ? m.sigma / m.brdf : kNominalLogSigma / std::sqrt(m.weight);
    all_sigma = all_sigma && m.sigma > 0;
    rows.push_back({g, classify_row(sg), std::log(m.brdf), 1.0 / log_sigma});
  }
  ReferenceFit fit;
  for (RowClass c : {RowClass::near_zero_bistatic, RowClass::specular, RowClass::other}) fit.rows_per_class[c] = 0;
  for (const Row& r : rows) ++fit.rows_per_class[r.cls];

  Layout layout{o.form, {}, {}, wavelength_um, {}};
  if (o.form == FirstSurface::Form::table) {
    std::vector<double> theta;
    for (const Row& r : rows) theta.push_back(r.g.theta_n_deg);
    layout.nodes_deg = place_nodes(theta, theta.size());
    fit.table_nodes_deg = layout.nodes_deg;
  }
  for (const auto& [name, value] : o.fixed) {
    if ((name == "B" || name == "s") && o.form == FirstSurface::Form::table)
      throw InputError({"<command line>", 0, 0}, "--fix", name + " is a parameter of a gaussian or cauchy f0, not of a table");
    layout.held[layout.index_of(name)] = value;
  }
  for (const auto& [name, range] : o.ranges) {
    if ((name == "B" || name == "s") && o.form == FirstSurface::Form::table)
      throw InputError({"<command line>", 0, 0}, "--range", name + " is a parameter of a gaussian or cauchy f0, not of a table");
    layout.ranges[layout.index_of(name)] = range;
  }
  const size_t free = layout.size() - layout.held.size();
  const size_t constraints = rows.size() + (o.dhr_target ? 1 : 0);
  if (constraints < free) {
    std::string names;
    for (size_t i = 0; i < layout.size(); ++i)
      if (!layout.held.count(i)) names += (names.empty() ? "" : ", ") + layout.name_of(i);
    throw InputError({where, 0, 0}, field,
                     std::to_string(rows.size()) + " rows cannot determine " + std::to_string(free) +
                         " free parameters (" + names + "): add rows or hold some with --fix");
  }

  // Each start is refined in two stages, the f0 shape and the reflectances
  // first with n, k, tau and Omega held at their seeds, then everything: the
  // index and the shadowing trade off against the lobe, and released at once
  // from a poor lobe they wander to a local minimum (n below 1, Omega at 0).
  // Three shadowing starts cover the catalog's range; the lowest cost wins.
  std::optional<Solved> best;
  for (auto [tau0, omega0] : std::vector<std::pair<double, double>>{{30, 50}, {10, 15}, {60, 90}}) {
    std::vector<double> x0 = seed(layout, rows, o, tau0, omega0);
    Layout staged = layout;
    for (const char* name : {"tau", "omega", "n", "k"}) {
      const size_t i = layout.index_of(name);
      if (!staged.held.count(i)) staged.held[i] = layout.value(x0.data(), i);
    }
    const Solved a = solve(staged, rows, x0, o, false, !all_sigma);
    Solved b = solve(layout, rows, a.x, o, false, !all_sigma);
    b.iterations += a.iterations;
    if (!best || b.cost < best->cost) best = std::move(b);
  }
  Solved s = std::move(*best);
  fit.rms_log_free = rms_log(layout, rows, s.x.data());
  if (o.dhr_target) {
    fit.dhr_free = directional_albedo(Reference(layout.params(s.x.data())), Degrees(o.dhr_incidence_deg)).total();
    const int first = s.iterations;
    s = solve(layout, rows, s.x, o, true, !all_sigma);
    s.iterations += first;
    // Eq. 10 is linear in f0, rho_d and rho_v together, and so is A_j: scaling
    // the three by target / A_j makes the constraint exact (the solve above
    // leaves a residual of order its tolerance). Not when one is held.
    std::vector<size_t> linear{layout.index_of("rho_d"), layout.index_of("rho_v")};
    for (size_t i = 0; i < layout.shape_size(); ++i)
      if (layout.form == FirstSurface::Form::table || i == 0) linear.push_back(i);
    if (std::none_of(linear.begin(), linear.end(), [&](size_t i) { return layout.held.count(i) > 0; })) {
      const double a = directional_albedo(Reference(layout.params(s.x.data())), Degrees(o.dhr_incidence_deg)).total();
      for (size_t i : linear) s.x[i] += std::log(*o.dhr_target / a);
    }
    fit.dhr_constrained = directional_albedo(Reference(layout.params(s.x.data())), Degrees(o.dhr_incidence_deg)).total();
  }
  fit.iterations = s.iterations;
  fit.params = layout.params(s.x.data());

  std::vector<std::string> hints;
  if (fit.rows_per_class[RowClass::specular] == 0) hints.push_back("no specular rows");
  if (fit.rows_per_class[RowClass::near_zero_bistatic] == 0) hints.push_back("no near-zero-bistatic rows");
  std::string hint;
  for (const auto& h : hints) hint += (hint.empty() ? " (" : ", ") + h;
  if (!hint.empty()) hint += ")";
  std::string weak_nodes;
  for (size_t i = 0; i < layout.size(); ++i) {
    FittedParameter p{layout.name_of(i), layout.value(s.x.data(), i), layout.held.count(i) > 0, 0.0};
    const auto f = std::find(s.free.begin(), s.free.end(), i);
    if (f != s.free.end()) {
      const size_t q = static_cast<size_t>(f - s.free.begin());
      const double se_internal = std::sqrt(std::max(s.covariance(q, q), 0.0));
      p.stderr_ = s.undetermined[q] ? std::numeric_limits<double>::infinity()
                                    : (layout.is_log(i) ? p.value * se_internal : se_internal);
      // Not determined: a direction the rows leave flat, or an error as large
      // as the value (a factor e for the log-fitted ones, 0.5 for n and k).
      const bool weak = s.undetermined[q] || (layout.is_log(i) ? se_internal > 1.0 : se_internal > 0.5);
      if (weak && i < layout.shape_size() && layout.form == FirstSurface::Form::table)
        weak_nodes += (weak_nodes.empty() ? "" : ", ") + shortest_text(layout.nodes_deg[i]);
      else if (weak)
        fit.warnings.push_back(shortest_text(wavelength_um) + " um: " + p.name + " = " + shortest_text(p.value) +
                               " is not determined by the rows" + hint + ": standard error " +
                               (std::isfinite(p.stderr_) ? shortest_text(p.stderr_) : std::string("unbounded")) +
                               "; hold it with --fix or add rows");
    }
    fit.parameters.push_back(p);
  }
  if (!weak_nodes.empty())
    fit.warnings.insert(fit.warnings.begin(), shortest_text(wavelength_um) + " um: f0 at " + weak_nodes +
                                                  " deg is not determined by the rows to better than a factor e (the " +
                                                  "other terms outweigh it there): its standard errors are in the report");
  return fit;
}

}  // namespace nefbm
