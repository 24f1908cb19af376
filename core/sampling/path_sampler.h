#pragma once
// The one source of a path's random numbers. A number depends only on (seed,
// pixel, sample index, dimension), so images are the same whatever the
// threads, tiles, tile order, shards or resumes, and an error-targeted tile's
// extra rounds continue a pixel's sample indices.
//
// Dimensions are handed out in the order the integrator asks for them, one
// for each get1d() or get2d() call (render/integrator.cpp): the camera's
// jitter (2D) and lens (2D); then per path vertex, when it does next-event
// estimation, one pair for the light (its first number picks among the
// scene's lights and is rescaled to the picked one's first coordinate), the
// material's four numbers as two 2D pairs (SurfaceMaterial::sample; a
// material that reads one pair skips the second), and Russian roulette (1D)
// from the roulette depth on. A deeper vertex never reuses a dimension.
//
// sobol (SobolSampler): each dimension is its own copy of Sobol's first two
// dimensions, Owen-scrambled and index-shuffled by hashes of (seed, pixel,
// dimension) (numeric/sobol.h; pbrt-v4's padded Sobol sampler does the same
// with a permutation that needs the spp in advance, the shuffle here does not). A
// pixel's first 2^m samples are then stratified in every 2D pair, and pixels
// and pairs are decorrelated. Any spp works; powers of two stratify best.
// Two groups of the first vertex are stratified in 4D as well: the second
// pair of a group takes the first's shuffled index through joint_index
// (numeric/sobol.h) instead of a shuffle of its own, so each pair is still a
// net and the group a (3, m, 4)-net for m up to 13, where padded pairs would
// pair two nets at random and the 4D part of the integrand converge at the
// Monte Carlo rate. The groups are dimensions (3 with 1) and (5 with 4),
// counted from 1. Under next-event estimation (light, mis) these are the
// light's pair with the camera jitter (a pixel's direct light, where the
// edge of its surface meets a shadow's or a highlight's) and the material's
// second pair with its first (one 4D sample of the material). Without it
// (brdf, cosine) the material's pairs are dimensions 3 and 4, so its first
// pair is grouped with the camera jitter (the direct light such a path finds
// by hitting a light) and its second with the dimension after it. Deeper
// vertices stay padded.
// Sobol carries 32 bits, and get1d and get2d give just those. get2d_fine is
// for the one consumer that reads u finer, a material's first pair (its
// first number is rescaled for each choice it makes, its second gives an
// alias map's in-bin fraction): it fills the 21 bits below Sobol's from a
// hash of (seed, pixel, sample, dimension), so those stay exact.
// independent (IndependentSampler): SplitMix64 draws, one stream a pixel
// sample (for comparison).

#include <array>
#include <cstdint>
#include <string>

#include "numeric/random.h"
#include "numeric/sobol.h"

namespace nefbm {

enum class SamplerKind { sobol, independent };
const char* sampler_name(SamplerKind k);
bool parse_sampler(const std::string& text, SamplerKind& out);

// Both samplers share one interface: a Pixel made of (seed, pixel), then a
// sampler of it for each sample index, which hands out the path's numbers in
// order. The integrator is compiled for each (render/integrator.cpp), so
// neither pays for the other.
class SobolSampler {
 public:
  // What a pixel's samples share: its key and the hashes of its first
  // dimensions, computed once a pixel rather than once a sample (with the
  // next sample's jitter made early, render/integrator.cpp: sobol's samples
  // per second 1.035x on the Cornell box, 1.045x on vases).
  struct Pixel {
    static constexpr int kDimensions = 8;
    Pixel() = default;
    Pixel(uint64_t seed, uint64_t pixel) : key(Rng::mix(Rng::mix(seed + kGolden) ^ pixel)) {
      for (uint64_t d = 1; d <= kDimensions; ++d) hashes[d - 1] = dimension_hash(key, d);
    }
    uint64_t key;
    uint64_t hashes[kDimensions];  // of dimensions 1 to kDimensions
  };
  // `pixel` outlives the sampler.
  SobolSampler(const Pixel& pixel, uint32_t sample)
      : pixel_(&pixel), sample_key_(Rng::mix(sample + kGolden)), mirrored_sample_(reverse_bits(sample)) {}

  // Uniform on [0, 1) in steps of 2^-32: Sobol's own bits.
  double get1d() {
    const uint64_t h = next();
    const uint32_t x = static_cast<uint32_t>(pair_words(h));
    return unit(reverse_bits(laine_karras(x, static_cast<uint32_t>(h >> 32))));
  }
  std::array<double, 2> get2d() {
    const uint64_t xy = scrambled_pair(next());
    return {unit(static_cast<uint32_t>(xy >> 32)), unit(static_cast<uint32_t>(xy))};
  }
  // Uniform on [0, 1) to 2^-53, for a consumer that reads u finer than 2^-32
  // (a material's first pair: an alias map's in-bin fraction, a number
  // rescaled for each choice it makes). Sobol's 32 bits, and the 21 below
  // them from a hash of (seed, pixel, sample, dimension). Filling them only
  // here, with the replicates' split by mask and shift
  // (render/integrator.cpp) and the mirror's delta swaps (numeric/sobol.h):
  // sobol's samples per second 1.010x on vases; against independent's, from
  // 0.945x to 0.953x on vases (45 rounds) and from 0.960x to 0.964x on the
  // Cornell box (24 rounds).
  std::array<double, 2> get2d_fine() {
    const uint64_t h = next();
    const uint64_t xy = scrambled_pair(h);
    const uint64_t low = low_bits(h);
    return {fraction(static_cast<uint32_t>(xy >> 32), low), fraction(static_cast<uint32_t>(xy), low << 21)};
  }
  // A dimension its consumer would not read (a pinhole's lens, a point
  // light's position, a Lambertian vertex's second pair): the next call gets
  // the dimension after it.
  void skip1d() { skip(); }
  void skip2d() { skip(); }

 private:
  // The next dimension's hash of (seed, pixel, dimension): its low 32 bits
  // shuffle the index, its high ones scramble the first coordinate, a
  // product of it the second.
  uint64_t next() { return hash(++dimension_); }
  uint64_t hash(uint64_t dimension) const {
    return dimension <= Pixel::kDimensions ? pixel_->hashes[dimension - 1] : dimension_hash(pixel_->key, dimension);
  }
  static uint64_t dimension_hash(uint64_t pixel_key, uint64_t dimension) { return Rng::mix(pixel_key + kGolden * dimension); }
  // The shuffled index owen_scramble(sample, shuffle), mirrored.
  uint32_t shuffled_mirrored(uint64_t h) const { return laine_karras(mirrored_sample_, static_cast<uint32_t>(h)); }
  uint32_t shuffled(uint64_t h) const { return reverse_bits(shuffled_mirrored(h)); }
  // The words the current dimension's scrambles act on (sobol_pair_mirrored,
  // numeric/sobol.h) at its index: its own shuffled one, or in the second
  // pair of a group the first pair's through joint_index, each by a table
  // from the word to hand (sobol's samples per second 1.009x on the Cornell
  // box and 1.020x on vases for dimension 1's table, then 1.018x and 1.007x
  // for the index's in the same loads). The first pair's index is kept when
  // it is drawn (or skipped) for its second to read.
  uint64_t pair_words(uint64_t h) {
    if (dimension_ == kFirstLight || dimension_ == kFirstMaterial + 1) return kSobolPairAtJointIndex(group_first_);
    const uint64_t words = kSobolPairAtMirroredIndex(shuffled_mirrored(h));
    if (dimension_ == kCameraJitter || dimension_ == kFirstMaterial) group_first_ = static_cast<uint32_t>(words);
    return words;
  }
  // A skipped dimension that opens a group still leaves its index.
  void skip() {
    if (++dimension_ == kCameraJitter || dimension_ == kFirstMaterial) group_first_ = shuffled(hash(dimension_));
  }
  // The current pair's two words Owen-scrambled, then both mirrored in one
  // pass: x in the high half, y in the low.
  uint64_t scrambled_pair(uint64_t h) {
    const uint64_t words = pair_words(h);
    const uint32_t y_seed = static_cast<uint32_t>((h * 0xd1342543de82ef95ULL) >> 32);
    return reverse_bits(static_cast<uint64_t>(laine_karras(static_cast<uint32_t>(words >> 32), y_seed)) << 32 |
                        laine_karras(static_cast<uint32_t>(words), static_cast<uint32_t>(h >> 32)));
  }
  static double unit(uint32_t bits) { return static_cast<double>(bits) * 0x1.0p-32; }
  // A hash of (seed, pixel, dimension) and the sample: one multiply is
  // enough for bits below Sobol's 2^-32.
  uint64_t low_bits(uint64_t h) const { return (h ^ sample_key_) * 0xd6e8feb86659fd93ULL; }
  // 32 high bits from Sobol, 21 low ones the top bits of `low`
  // (low_bits()): (2^53 - 1) 2^-53 at most.
  static double fraction(uint32_t high, uint64_t low) {
    return static_cast<double>((static_cast<uint64_t>(high) << 21) | (low >> 43)) * 0x1.0p-53;
  }

  static constexpr uint64_t kGolden = 0x9e3779b97f4a7c15ULL;  // keeps a zero seed or pixel from hashing to 0
  // The groups' dimensions, counted from 1 (see the top of this file).
  static constexpr uint64_t kCameraJitter = 1, kFirstLight = 3, kFirstMaterial = 4;

  const Pixel* pixel_;
  uint64_t sample_key_;
  uint32_t mirrored_sample_;
  uint32_t group_first_ = 0;  // the shuffled index of the open group's first pair
  uint64_t dimension_ = 0;
};

class IndependentSampler {
 public:
  struct Pixel {
    Pixel() = default;
    Pixel(uint64_t seed, uint64_t pixel) : seed(seed), pixel(pixel) {}
    uint64_t seed, pixel;
  };
  IndependentSampler(const Pixel& p, uint32_t sample) : rng_(p.seed, (p.pixel << 24) ^ sample) {}

  // Uniform on [0, 1), 53 random bits.
  double get1d() { return rng_.uniform(); }
  std::array<double, 2> get2d() {
    const double u0 = rng_.uniform();
    return {u0, rng_.uniform()};
  }
  std::array<double, 2> get2d_fine() { return get2d(); }  // every number here has 53 bits
  // A skipped dimension still draws its numbers, so the stream stays that
  // of a consumer that reads them.
  void skip1d() { rng_.next(); }
  void skip2d() { rng_.next(), rng_.next(); }

 private:
  Rng rng_;
};

}  // namespace nefbm
