#pragma once
// The stability report. Per render: non-finite samples rejected, samples
// clamped, the largest sample, firefly pixels (one sample carrying more than
// half of the pixel's luminance), the energy balance per bounce and, for an
// error-targeted scene, the spp each tile reached as a picture. Per material
// and channel: stiffness (the table's peak-to-mean, the alias rows'
// normalised entropy) and fallbacks (rows with nothing to sample, so no
// specular sampling there). Per material and channel: the albedo figures at
// 80-89.9 deg, each explained as the model's own grazing gain and table error
// (reports/grazing_energy.h, as the energy report explains them).

#include <string>

#include "reports/report_summary.h"
#include "reports/report_context.h"

namespace nefbm {

ReportSummary write_stability_report(const ReportContext& ctx, const std::string& dir);

// The per-bounce energy balance of the renders as a section (figure and CSV
// written into dir), shared with the energy report.
ReportSection energy_balance_section(const ReportContext& ctx, const std::string& dir, std::vector<ReportFlag>& flags);

}  // namespace nefbm
