#pragma once
// Whether two renders of one scene differ beyond their noise, from each
// image's per-pixel means, variances and sample counts (the EXR's beauty,
// variance.* and count.Y layers; variance / count is the mean's squared
// standard error, PixelStats::variance).
//
// The verdict (docs/compare.md gives the reasoning and the measured rates):
// the difference of the two images' means is tested per channel over the
// whole image and over every block of 16, 32, 64, ... pixels a side smaller
// than the image, each a studentized sum
// T = sum(b - a) / sqrt(sum(var_a/n_a + var_b/n_b)); `changed` when any |T|
// passes the Bonferroni threshold for a family false-alarm rate of
// kCompareFalseAlarm, or when pixels of zero variance in both runs differ
// (a deterministic change). Sums over many pixels keep T near Gaussian
// where per-pixel z-scores from few heavy-tailed samples are not, and a single
// firefly moves its own pixel's variance as much as its mean, so it cannot
// carry a block. Two runs sharing one seed vary less than their variances
// say, which only lowers |T|: the test stays conservative there.

#include <string>
#include <vector>

namespace nefbm {

// Nominal family false-alarm rate per image: a tenth of the 1e-3 the
// comparison promises, so skewed path-tracing noise has room (docs/compare.md).
inline constexpr double kCompareFalseAlarm = 1e-4;
inline constexpr int kCompareBlock = 16;  // pixels a side of the smallest blocks

// A render as its EXR holds it: width x height pixels, row-major.
struct RenderedImage {
  int width = 0, height = 0;
  std::vector<float> mean;      // 3 a pixel, R G B
  std::vector<float> variance;  // 3 a pixel: over count, the mean's squared standard error
  std::vector<float> count;     // samples a pixel
};

// Reads image.exr's beauty, variance and count layers; InputError naming the
// file when one is missing.
RenderedImage read_rendered_image(const std::string& exr_path);

struct ImageComparison {
  bool changed = false;
  std::string reason;  // why changed (or "" when not)
  // Over pixel-channels both runs sampled at least twice (and not zero
  // variance in both): the share with |z| > 4, and what Gaussian noise gives
  // (2 (1 - Phi(4)) = 6.3e-5).
  double z_outlier_fraction = 0, expected_outlier_fraction = 0;
  // mean over pixel-channels of (b - a)^2 / (a^2 + 0.01)
  double relmse = 0;
  // B's mean luminance (Rec. 709 weights) minus A's, and its standard error
  // (channels taken as independent).
  double mean_change = 0, mean_change_stderr = 0;
  double max_abs_t = 0, threshold = 0;  // the largest |T| of the family, and the level it must pass
  size_t tested = 0;                    // pixel-channels with a variance estimate
  size_t deterministic_differences = 0;  // pixel-channels of zero variance in both that differ
  bool identical = false;               // bit for bit
  std::vector<double> z;                // per pixel: the signed z of its channel of largest |z| (0 untested)
};

// Throws std::invalid_argument when the sizes differ (the caller says so first).
ImageComparison compare_images(const RenderedImage& a, const RenderedImage& b, double false_alarm = kCompareFalseAlarm);

// The two-sided Gaussian threshold for `tests` tests at a family rate `alpha`:
// Phi^-1(1 - alpha / (2 tests)).
double bonferroni_threshold(double alpha, size_t tests);

}  // namespace nefbm
