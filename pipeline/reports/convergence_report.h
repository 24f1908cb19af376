#pragma once
// The convergence report: error against run time. For each of its scenes,
// sampling strategies and samplers (sobol, independent), the image is rendered progressively at 1, 2, 4, ...,
// max_spp samples per pixel (each level adds samples to the last, so its
// time is the cumulative wall-clock time), and each level's relMSE and RMSE
// are measured against a reference: for a white furnace (one sphere under a
// uniform environment), the analytic answer, radiance x the tabulated
// material's directional albedo at each pixel's view angle, averaged over
// the pixel; otherwise a render at reference_spp with mis and an independent
// seed, cached under <cache>/reference/. Gives log-log plots against spp and
// seconds with fitted slopes, the time to reach relMSE 1e-2 and 1e-3, and an
// equal-time comparison of the strategies and samplers: per strategy, a
// sentence of how many times lower sobol's relMSE is than independent's.

#include <optional>
#include <string>

#include "reports/report_summary.h"
#include "reports/report_context.h"

namespace nefbm {

ReportSummary write_convergence_report(const ReportContext& ctx, const std::string& dir);

// A white furnace (one untextured sphere, one uniform environment light, its
// light returned): its reference is analytic and renders nothing; nullptr
// for any other scene.
const EnvironmentLight* furnace_light(const SceneSpec& spec);

// relMSE of an image against a reference: the mean over pixels and channels
// of (x - r)^2 / (r^2 + 0.01).
double relative_mse(const std::vector<float>& x, const std::vector<float>& ref);

// Least-squares slope of log y against log x (points with x, y > 0);
// nullopt with fewer than two distinct such x.
std::optional<double> log_log_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace nefbm
