#pragma once
// A whole material fitted from measurement files (nefbm fit): one reference
// per measured wavelength (reference_fit.h), the eq. 11 DHR spectrum when
// given, and the material file written from them, with its `source:` block.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "measurement_file.h"
#include "reference_fit.h"

namespace nefbm {

struct MaterialFitOptions {
  std::string id, name, category;
  FirstSurface::Form form = FirstSurface::Form::table;
  std::map<std::string, double> fixed;
  std::map<std::string, std::pair<double, double>> ranges;
  std::string note;  // kept in source.note: what was chosen, and why
  std::string description;  // the file's description: key, when given
};

// One row as the written material reproduces it (eq. 11 at the row's
// wavelength, so exactly what a render of the file uses).
struct RowResidual {
  MeasurementRow row;
  RowClass cls;
  double model = 0;  // 1/sr
  double log_ratio() const;  // ln(model / measured)
};

struct ClassFigures {
  int rows = 0;
  double rms_log = 0;    // RMS of ln(model / measured)
  double worst_rel = 0;  // largest |model / measured - 1|
};

struct ReferenceSummary {
  ReferenceFit fit;
  std::map<std::string, ClassFigures> figures;  // per class name, and "all"
  std::optional<double> dhr_target;
};

struct MaterialFit {
  std::string yaml;  // the material file's bytes: read back, it gives the same material
  std::vector<ReferenceSummary> references;
  std::vector<RowResidual> residuals;  // every fitted row, in file order
  std::vector<MeasurementRow> left_out;
  std::vector<std::string> warnings;
};

// `where` is the measurement file's path, for messages. Refusals are
// InputErrors (exit status 2).
MaterialFit fit_material(const MeasurementFile& m, const std::optional<DhrFile>& dhr, const MaterialFitOptions& o,
                         const std::string& where);

// Leave-one-out: for each fitted row, the material fitted to all the other
// rows (same files otherwise, same options), evaluated at that row:
// ln(model / measured) per row, in file order. Rows whose wavelength then has
// too few rows are refused as fit_material refuses them.
std::vector<double> leave_one_out(const MeasurementFile& m, const std::optional<DhrFile>& dhr, const MaterialFitOptions& o,
                                  const std::string& where);

// "n=1.52,k=0" as name -> value; an InputError naming --fix for an unknown
// name, a repeated one or a value the material reader would refuse.
std::map<std::string, double> parse_fix_option(const std::string& text);
// "tau=3..40,omega=20..80" as name -> [lo, hi], lo <= hi, refused as --range
// by the same rules.
std::map<std::string, std::pair<double, double>> parse_range_option(const std::string& text);

}  // namespace nefbm
