#pragma once
// The catalog report: the for_each_material renders of a job (every
// material on the standard object, for the nightly catalog) as one labelled
// contact sheet, PNG and EXR.

#include <string>

#include "reports/report_summary.h"
#include "reports/report_context.h"

namespace nefbm {

ReportSummary write_catalog_report(const ReportContext& ctx, const std::string& dir);

}  // namespace nefbm
