#include "reports/brdf_report.h"

#include "reports/brdf_views.h"
#include "text_format.h"

namespace nefbm {

ReportSummary write_brdf_report(const ReportContext& ctx, const std::string& dir) {
  ReportSummary s;
  s.kind = "brdf";
  s.title = "BRDF views";
  for (const MaterialTables& mt : ctx.materials) {
    const Material& m = *mt.material;
    ReportSection sec;
    sec.title = mt.name + " " + m.info().name;
    for (int c = 0; c < 3; ++c)
      for (const BrdfFigure& f : write_brdf_views(dir, m, mt.name, default_channels()[c], mt.channels[c].table.get()))
        sec.figures.push_back({f.file, f.caption});
    s.sections.push_back(std::move(sec));
  }
  s.summary.push_back("In-plane curves, lobes and hemisphere pictures of " +
                      counted(ctx.materials.size(), "material") + ", per channel.");
  return s;
}

}  // namespace nefbm
