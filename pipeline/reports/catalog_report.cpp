#include "reports/catalog_report.h"

#include <cmath>

#include "catalog.h"
#include "image/exr_file.h"
#include "reports/contact_sheet.h"
#include "text_format.h"

namespace nefbm {

ReportSummary write_catalog_report(const ReportContext& ctx, const std::string& dir) {
  ReportSummary s;
  s.kind = "catalog";
  s.title = "Material catalog";
  std::vector<LabelledImage> cells;
  for (const RenderInput& r : ctx.renders) {
    const std::string& id = r.scene->material_override;
    std::string label = id;
    for (const CatalogEntry& e : shared_catalog(ctx.catalog_dir).entries())
      if (e.id == id) label += " " + e.name;
    cells.push_back({label, read_exr_rgb(r.image_exr)});
  }
  ContactSheetLayout layout;
  layout.columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(cells.size()) * 1.5)));
  write_contact_sheet(dir + "/contact_sheet.png", dir + "/contact_sheet.exr", cells, layout);
  ReportSection sec;
  sec.title = "Contact sheet";
  // The job's name for the scene (a for_each_material render is named
  // <scene>-<id>), which the report's key covers through its renders.
  std::string scene;
  if (!ctx.renders.empty()) {
    const SceneJob& first = *ctx.renders.front().scene;
    scene = first.name.substr(0, first.name.size() - first.material_override.size() - 1);
  }
  sec.text = counted(cells.size(), "material") + ", each rendered on the scene " + scene + ".";
  sec.figures.push_back({"contact_sheet.png", "Every material of the catalog job, labelled with its id and name "
                                              "(tone-mapped sRGB preview)."});
  sec.data.push_back({"contact_sheet.exr", "The same sheet as linear radiance, W/(sr m^2), labels burned in."});
  s.sections.push_back(std::move(sec));
  s.summary.push_back(counted(cells.size(), "material") + " on one sheet.");
  return s;
}

}  // namespace nefbm
