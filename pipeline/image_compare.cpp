#include "image_compare.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "image/exr_file.h"

namespace nefbm {

namespace {

constexpr double kLuminance[3] = {0.2126, 0.7152, 0.0722};  // Rec. 709

// Per channel, the sums a studentized difference is made of.
struct Sums {
  double diff = 0, var = 0;
  void add(double d, double v) { diff += d, var += v; }
  double t() const { return var > 0 ? diff / std::sqrt(var) : 0.0; }
};

}  // namespace

RenderedImage read_rendered_image(const std::string& exr_path) {
  RenderedImage r;
  Image mean = read_exr_rgb(exr_path);
  Image var = read_exr_layer(exr_path, "variance");
  Image count = read_exr_layer(exr_path, "count");
  r.width = mean.width;
  r.height = mean.height;
  r.mean = std::move(mean.rgb);
  r.variance = std::move(var.rgb);
  r.count.resize(static_cast<size_t>(r.width) * r.height);
  for (size_t i = 0; i < r.count.size(); ++i) r.count[i] = count.rgb[3 * i];
  return r;
}

double bonferroni_threshold(double alpha, size_t tests) {
  // erfc(t / sqrt 2) = P(|Z| > t), decreasing in t: bisection to double precision.
  const double target = alpha / static_cast<double>(std::max<size_t>(tests, 1));
  double lo = 0, hi = 40;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::erfc(mid / std::sqrt(2.0)) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ImageComparison compare_images(const RenderedImage& a, const RenderedImage& b, double false_alarm) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("images of different sizes");
  const int w = a.width, h = a.height;
  // Blocks of 16, 32, 64, ... pixels a side, while smaller than the image: a
  // change confined to an object is tested at about its own size, where the
  // rest of the image's noise does not dilute it.
  struct Grid {
    int size, columns;
    std::vector<Sums> sums;  // 3 a block, R G B
  };
  std::vector<Grid> grids;
  for (int size = kCompareBlock; size < std::max(w, h); size *= 2) {
    const int columns = (w + size - 1) / size, rows = (h + size - 1) / size;
    grids.push_back({size, columns, std::vector<Sums>(3 * static_cast<size_t>(columns) * rows)});
  }
  ImageComparison out;
  out.identical = a.mean == b.mean && a.variance == b.variance && a.count == b.count;
  out.z.assign(static_cast<size_t>(w) * h, 0.0);
  Sums whole[3];
  size_t outliers = 0;
  double relmse = 0, lum_a = 0, lum_b = 0, lum_var = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y) * w + x;
      const double na = a.count[p], nb = b.count[p];
      double largest = 0;
      for (int c = 0; c < 3; ++c) {
        const double ma = a.mean[3 * p + c], mb = b.mean[3 * p + c];
        lum_a += kLuminance[c] * ma;
        lum_b += kLuminance[c] * mb;
        // Fewer than two samples give no variance: such a pixel is left out.
        if (na < 2 || nb < 2) continue;
        const double v = a.variance[3 * p + c] / na + b.variance[3 * p + c] / nb;
        lum_var += kLuminance[c] * kLuminance[c] * v;
        if (v <= 0) {
          // Every sample of each run alike: any difference is no noise
          // (beyond float rounding of the two means).
          out.deterministic_differences += std::fabs(mb - ma) > 1e-6 * std::max(std::fabs(ma), std::fabs(mb));
          continue;
        }
        const double z = (mb - ma) / std::sqrt(v);
        ++out.tested;
        outliers += std::fabs(z) > 4;
        relmse += (mb - ma) * (mb - ma) / (ma * ma + 0.01);
        if (std::fabs(z) > std::fabs(largest)) largest = z;
        whole[c].add(mb - ma, v);
        for (Grid& g : grids) g.sums[3 * (static_cast<size_t>(y / g.size) * g.columns + x / g.size) + c].add(mb - ma, v);
      }
      out.z[p] = largest;
    }
  const double n = static_cast<double>(w) * h;
  out.z_outlier_fraction = out.tested ? static_cast<double>(outliers) / out.tested : 0.0;
  out.expected_outlier_fraction = std::erfc(4.0 / std::sqrt(2.0));
  out.relmse = out.tested ? relmse / out.tested : 0.0;
  out.mean_change = (lum_b - lum_a) / n;
  out.mean_change_stderr = std::sqrt(lum_var) / n;
  size_t family = 0;
  const auto test = [&](const Sums& s) {
    family += s.var > 0;
    out.max_abs_t = std::max(out.max_abs_t, std::fabs(s.t()));
  };
  for (const Sums& s : whole) test(s);
  for (const Grid& g : grids)
    for (const Sums& s : g.sums) test(s);
  out.threshold = bonferroni_threshold(false_alarm, family);
  if (out.deterministic_differences > 0) {
    out.changed = true;
    out.reason = std::to_string(out.deterministic_differences) + " pixel channels without noise differ";
  } else if (out.max_abs_t > out.threshold) {
    out.changed = true;
    char buf[128];
    std::snprintf(buf, sizeof buf, "|T| = %.3g beyond %.3g (family false-alarm rate %.0e)", out.max_abs_t, out.threshold,
                  false_alarm);
    out.reason = buf;
  } else if (out.tested == 0 && !out.identical) {
    // Nothing to measure noise by (1 spp): only bit-identical images are alike.
    out.changed = true;
    out.reason = "images differ and carry no variance (fewer than 2 samples a pixel)";
  }
  return out;
}

}  // namespace nefbm
