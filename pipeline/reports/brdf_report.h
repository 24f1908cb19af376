#pragma once
// The BRDF report: for every material of the job, in-plane BRDF curves at
// several theta_i and lobe pictures, like the paper's Figs. 6 and 7, per
// channel, with the table's lookups beside the model's values.

#include <string>

#include "reports/report_summary.h"
#include "reports/report_context.h"

namespace nefbm {

ReportSummary write_brdf_report(const ReportContext& ctx, const std::string& dir);

}  // namespace nefbm
