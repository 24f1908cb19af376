#pragma once
// The resolution sweep report: for each material and channel, against the
// swept resolutions, the table's lookup error (L2, max), its albedo error,
// build seconds and bytes, and the renders' error at equal spp (against the
// render at the finest resolution and the highest spp of the same scene).
// Recommends the smallest resolution per channel that keeps the albedo error
// under the target at every theta_i up to max_theta_deg.

#include <string>

#include "reports/report_summary.h"
#include "reports/report_context.h"

namespace nefbm {

ReportSummary write_sweep_report(const ReportContext& ctx, const std::string& dir);

}  // namespace nefbm
