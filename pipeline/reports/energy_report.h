#pragma once
// The energy report: for each material and channel, directional albedo
// against theta_i from 0 to 89.9 deg, per term, from the model's quadrature,
// from the table and from the alias sampler (with its standard error);
// flagged where it exceeds 1 and where it exceeds the material's DHR, with the
// growth near grazing set beside the paper's grazing value
// 1 + pi rho_D + 4 pi rho_V; and the job's renders' energy balance per
// bounce (stability_report.h); and each material's DHR against wavelength
// (dhr_spectrum.h). JSON, CSV and two SVGs a material.

#include <string>

#include "reports/report_summary.h"
#include "reports/report_context.h"

namespace nefbm {

ReportSummary write_energy_report(const ReportContext& ctx, const std::string& dir);

}  // namespace nefbm
