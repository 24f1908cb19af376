// write_report (report_context.h): a report artifact handed to its kind's writer.

#include <stdexcept>

#include "reports/brdf_report.h"
#include "reports/catalog_report.h"
#include "reports/convergence_report.h"
#include "reports/energy_report.h"
#include "reports/report_context.h"
#include "reports/stability_report.h"
#include "reports/sweep_report.h"

namespace nefbm {

void write_report(const ReportContext& ctx, const std::string& dir) {
  const std::string& k = ctx.spec->kind;
  ReportSummary s;
  if (k == "energy") s = write_energy_report(ctx, dir);
  else if (k == "convergence") s = write_convergence_report(ctx, dir);
  else if (k == "stability") s = write_stability_report(ctx, dir);
  else if (k == "sweep") s = write_sweep_report(ctx, dir);
  else if (k == "catalog") s = write_catalog_report(ctx, dir);
  else if (k == "brdf") s = write_brdf_report(ctx, dir);
  else throw std::logic_error("report kind '" + k + "' has no writer");
  write_summary(dir, s);
}

}  // namespace nefbm
