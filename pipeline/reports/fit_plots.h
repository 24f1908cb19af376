#pragma once
// The plots of nefbm fit's report, after the paper's Fig. 9: measured points
// over the modeled curve (the written material, eq. 11 at the reference
// wavelength), log BRDF. One function a kind of scan; each draws only the
// in-plane rows (phi 0 or 180) of its class at one reference wavelength,
// writes its SVGs into `dir` and returns their file names, none when the
// class has no such rows.

#include <optional>
#include <string>
#include <vector>

#include "material_fit.h"
#include "model/material.h"

namespace nefbm {

// An in-plane row seen with the source at azimuth 0: the source's polar angle
// (deg, >= 0) and the receiver's, signed + on the specular side (dphi 180)
// and - on the source's; nullopt for a row out of the plane.
struct InPlaneAngles {
  double source_deg = 0, receiver_deg = 0;
};
std::optional<InPlaneAngles> in_plane_angles(const MeasurementRow& r);

// BRDF against theta_N, near-zero-bistatic rows (of any azimuth) over the
// in-plane curve at their median bistatic angle: near_zero_bistatic_<L>um.svg.
std::optional<std::string> write_near_zero_bistatic_plot(const std::string& dir, const Material& m,
                                                         const std::vector<RowResidual>& rows, double lambda_um);

// BRDF against the signed theta_r, one series of points for each measured
// source angle of the specular rows, each with the curve through its scan:
// specular_<L>um.svg.
std::optional<std::string> write_specular_plot(const std::string& dir, const Material& m,
                                               const std::vector<RowResidual>& rows, double lambda_um);

// BRDF against the signed theta_r, the `other` rows, one plot for each source
// angle: fixed_source_<L>um_theta_i_<T>.svg.
std::vector<std::string> write_fixed_source_plots(const std::string& dir, const Material& m,
                                                  const std::vector<RowResidual>& rows, double lambda_um);

// The three kinds for every reference of the fit, in reference order.
std::vector<std::string> write_fit_plots(const std::string& dir, const Material& m, const MaterialFit& fit);

}  // namespace nefbm
