// Tunes the colour sky mask's thresholds on synthetic segments with ground truth (skydome synth),
// and measures a setting on other segments. docs/colour_masks.md, "How the defaults were chosen",
// gives the grid, the criterion and the commands; this file is the tool, not a benchmark.
//
//   bench_tune_colour_masks [--false-weight W] [--top N] [--threads N] [--c-b LIST]
//       [--c-min LIST] [--grey LIST] [--bloom LIST] [--opening LIST] [--min-component LIST]
//       [--closing LIST] SEGMENT_DIR...
//       the grid search (LIST: comma-separated values replacing the built-in list): prints the
//       best settings and the header defaults' scores.
//   bench_tune_colour_masks --regime [--switch LIST] [--c-b LIST] [--c-min LIST] [--grey LIST]
//       [--neutral LIST] SEGMENT_DIR...
//       the sky regimes (docs/colour_masks.md, "Sky regimes"): each segment's blue-sky share at the
//       clear (header) set, then a grid over the switch and eq. 1's overcast set (c_b, c_min,
//       grey, neutral saturation; bloom and morphology the header's), each segment scored with the set its share
//       gives it.
//   bench_tune_colour_masks --front CSV [--per-segment CSV] [--fused CSV] [--c-b LIST] [--c-min LIST]
//       [--grey LIST] [--neutral LIST] [--bloom LIST] [--opening LIST] [--min-component LIST]
//       [--closing LIST] SEGMENT_DIR...
//       the false-sky / missed-sky trade-off (docs/results.md, "Fused against the colour-only
//       front"): every setting of the full product of the lists (neutral: the header's unless
//       given), pooled over the segments (counts summed), written to CSV with its Pareto front
//       flagged, the pipeline's own colour masks (header sets, regime per segment) as one more
//       row; --per-segment writes each setting's counts per segment. --fused (rows source,
//       segment,counted,false_px,missed_px: other masks on the same segments) puts those masks on
//       the front, pooled and per preset (the segment name less its _sN): the colour front's
//       least false sky at their missed sky and least missed sky at their false sky, for one
//       setting on all segments and per regime (one setting on the segments the pipeline classes
//       clear, another on those it classes overcast). Pass short lists: the built-in ones make
//       165,888 settings (~0.25 s each on 72 images of 640 x 480, 2 threads).
//   bench_tune_colour_masks --evaluate [--preview-dir DIR] SEGMENT_DIR...
//       the header defaults only, through ComputeColourSkyMask itself, with the regime the
//       pipeline would choose per segment: per segment regime, error rate, false and missed sky,
//       false sky per truth class, blue-sky purity; previews if asked.
//
// Which pose: the mask's horizon cut uses the manifest's GIVEN pose (what the pipeline sees); the
// score counts the pixels above the horizon of the TRUE pose (truth.json) and not overexposed, as
// the contract's mask error rate and `skydome eval` do. Truth: truth/labels_sky (255 = sky) and
// truth/labels (the class, for the breakdown).
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/radiometry.hpp"
#include "skydome/core/segment_images.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "skydome/segmentation/camera_mask_inputs.hpp"
#include "skydome/segmentation/horizon.hpp"
#include "skydome/segmentation/morphology.hpp"
#include "skydome/segmentation/overexposure.hpp"
#include "skydome/segmentation/sky_mask.hpp"
#include "skydome/segmentation/sky_regime.hpp"

#include "pareto_front.hpp"

namespace {

namespace fs = std::filesystem;
using skydome::SkyMaskOptions;

constexpr int kTruthClasses = 9;  // docs/synth.md: 0 none .. 8 other
const std::array<const char*, kTruthClasses> kClassNames = {
    "none", "sky", "cloud", "sun", "building", "window", "vegetation", "ground", "other"};

// The grid (docs/colour_masks.md). Stage 1: eq. 1 and bloom at the header's morphology; stage 2:
// morphology and closing for the 5 best of stage 1.
std::vector<double> kCb = {-0.6, -0.2, 0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
std::vector<double> kCMin = {0.01, 0.02, 0.03, 0.04, 0.06, 0.08, 0.10, 0.12, 0.15};
std::vector<double> kGrey = {0.0, 0.004, 0.016, 0.032, 0.048, 0.064};
std::vector<int> kBloom = {0, 2, 4, 8};
std::vector<int> kOpening = {0, 1, 2, 3};
std::vector<double> kMinComponent = {0.0, 0.0005, 0.001, 0.002, 0.005, 0.01};
std::vector<int> kClosing = {0, 1, 2, 4};

// "a,b,c" -> values (the command line's --c-b etc. replace a list of the grid).
template <typename T>
std::vector<T> ParseList(const std::string& text) {
  std::vector<T> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    values.push_back(static_cast<T>(std::stod(text.substr(start, comma - start))));
    start = comma + 1;
  }
  return values;
}

// One image with everything that does not depend on the setting.
struct TuneImage {
  std::string name;
  int width_px = 0;
  int height_px = 0;
  skydome::LinearImage radiance;
  skydome::MaskInputs inputs;
  std::vector<float> elevation_given_deg;
  // Eq. 1's inputs per pixel, computed as ComputeColourSkyMask does.
  std::vector<double> dn_max;
  std::vector<double> spread;
  std::vector<double> ratio;
  std::vector<double> smallest_scale;
  std::vector<double> brightest;  // max of the white-balanced radiance (the neutral rule's max)
  std::vector<std::uint8_t> cut;  // below the given horizon, no ray, or overexposed
  std::vector<std::uint8_t> overexposed;
  std::map<int, std::vector<std::uint8_t>> bloom;  // per radius in kBloom (overexposed included)
  std::vector<std::uint8_t> counted;               // true elevation > 0 and not overexposed
  std::vector<std::uint8_t> truth_sky;
  std::vector<std::uint8_t> truth_class;
};

struct TuneSegment {
  std::string name;
  skydome::BlueSkyCount blue;  // at the clear (header) set, as the pipeline counts it
  std::vector<std::unique_ptr<skydome::FlatField>> flats;  // MaskInputs point into these
  std::vector<TuneImage> images;
};

struct Counts {
  long long counted = 0;
  long long false_sky = 0;
  long long missed_sky = 0;
  std::array<long long, kTruthClasses> false_by_class{};
  std::array<long long, kTruthClasses> class_pixels{};
  long long blue = 0;           // labelled blue sky (evaluate mode)
  long long blue_true_sky = 0;  // of which truth class sky (1)
  void Add(const Counts& o) {
    counted += o.counted;
    false_sky += o.false_sky;
    missed_sky += o.missed_sky;
    for (int c = 0; c < kTruthClasses; ++c) {
      false_by_class[c] += o.false_by_class[c];
      class_pixels[c] += o.class_pixels[c];
    }
    blue += o.blue;
    blue_true_sky += o.blue_true_sky;
  }
  double FalseRate() const { return counted ? double(false_sky) / counted : 0.0; }
  double MissedRate() const { return counted ? double(missed_sky) / counted : 0.0; }
  double ErrorRate() const { return FalseRate() + MissedRate(); }
};

struct Score {
  SkyMaskOptions options;
  std::vector<Counts> per_segment;
  double cost = 0;  // mean over segments of missed + W false
  double mean_false = 0;
  double mean_missed = 0;
};

std::vector<std::uint8_t> ReadBinaryPng(const fs::path& path, int width_px, int height_px) {
  const skydome::RawImage raw = skydome::ReadImage(path);
  if (raw.stored.width_px != width_px || raw.stored.height_px != height_px) {
    throw std::runtime_error(path.string() + ": not the image's size");
  }
  std::vector<std::uint8_t> values(raw.stored.PixelCount());
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = static_cast<std::uint8_t>(raw.stored.rgb[3 * i]);
  }
  return values;
}

skydome::Pose PoseOf(const nlohmann::json& pose, const std::string& where) {
  const auto& q = pose.at("rotation_wxyz");
  const auto& c = pose.at("position");
  return skydome::MakePose(q[0], q[1], q[2], q[3],
                           Eigen::Vector3d(c[0].get<double>(), c[1].get<double>(), c[2].get<double>()),
                           where);
}

std::vector<float> ElevationsOf(const skydome::Camera& camera, const skydome::Pose& pose) {
  std::vector<Eigen::Vector3f> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  const Eigen::Matrix3f rotation = pose.R_world_from_camera.toRotationMatrix().cast<float>();
  for (auto& ray : rays) ray = rotation * ray;
  return skydome::ElevationsDeg(rays, valid);
}

// Eq. 1's per-pixel inputs, the same arithmetic as sky_mask.cpp's ColourReason (white-balanced).
void PrecomputeColour(TuneImage& image) {
  const std::size_t n = image.radiance.PixelCount();
  image.dn_max.resize(n);
  image.spread.resize(n);
  image.ratio.resize(n);
  image.smallest_scale.resize(n);
  image.brightest.resize(n);
  const auto& in = image.inputs;
  for (std::size_t i = 0; i < n; ++i) {
    std::array<float, 3> l{};
    std::array<float, 3> dn{};
    double smallest = 0.0;
    for (int c = 0; c < 3; ++c) {
      l[c] = static_cast<float>(std::max(image.radiance.rgb[3 * i + c], 0.0f) * in.white_balance[c]);
      const double flat = in.flat_field_rgb.empty() ? 1.0 : in.flat_field_rgb[3 * i + c];
      const double scale = in.dn_per_radiance[c] / in.white_balance[c] * flat;
      dn[c] = static_cast<float>(l[c] * scale);
      smallest = c == 0 ? scale : std::min(smallest, scale);
    }
    image.dn_max[i] = std::max({dn[0], dn[1], dn[2]});
    const double r = l[0], g = l[1], b = l[2];
    image.brightest[i] = std::max({r, g, b});
    image.spread[i] = image.brightest[i] - std::min({r, g, b});
    image.ratio[i] = image.spread[i] > 0.0 ? (r - b) / image.spread[i] : 0.0;
    image.smallest_scale[i] = smallest;
  }
}

void PrecomputeSets(TuneImage& image, const std::vector<float>& elevation_true_deg,
                    double horizon_deg) {
  const std::size_t n = image.radiance.PixelCount();
  image.overexposed = skydome::OverexposedPixels(image.radiance);
  std::vector<int> radii = kBloom;
  radii.push_back(SkyMaskOptions{}.bloom_radius_px);  // the header defaults are scored too
  for (int r : radii) {
    if (image.bloom.count(r)) continue;
    image.bloom[r] = skydome::GrowOverexposure(image.overexposed, image.width_px, image.height_px, r);
  }
  image.cut.assign(n, 0);
  image.counted.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const float e = image.elevation_given_deg[i];
    image.cut[i] = (std::isnan(e) || !(double(e) >= horizon_deg) || image.overexposed[i]) ? 1 : 0;
    image.counted[i] = (elevation_true_deg[i] > 0.0f && !image.overexposed[i]) ? 1 : 0;
  }
}

TuneSegment LoadSegment(const fs::path& dir) {
  TuneSegment segment;
  segment.name = dir.filename().string();
  if (segment.name.empty()) segment.name = dir.parent_path().filename().string();
  const skydome::SegmentManifest manifest = skydome::LoadSegmentManifest(dir / "segment.json");
  std::ifstream truth_file(dir / "truth" / "truth.json");
  if (!truth_file) throw std::runtime_error((dir / "truth/truth.json").string() + ": cannot read");
  const nlohmann::json truth = nlohmann::json::parse(truth_file);
  std::map<std::string, const nlohmann::json*> truth_of;
  for (const auto& entry : truth.at("images")) truth_of[entry.at("file").get<std::string>()] = &entry;

  std::map<std::string, const skydome::FlatField*> flat_of;
  for (const auto& [name, camera] : manifest.cameras) {
    if (camera.flat_field.empty()) continue;
    segment.flats.push_back(std::make_unique<skydome::FlatField>(skydome::LoadFlatField(camera.flat_field)));
    flat_of[name] = segment.flats.back().get();
  }
  const double horizon_deg = SkyMaskOptions{}.horizon_deg;
  for (const auto& entry : manifest.images) {
    const skydome::CameraSpec& spec = manifest.cameras.at(entry.camera);
    const nlohmann::json& t = *truth_of.at(entry.file);
    const skydome::FlatField* flat = flat_of.count(entry.camera) ? flat_of[entry.camera] : nullptr;
    const skydome::Camera camera = skydome::Camera::Create(spec.intrinsics, "cameras." + entry.camera);
    TuneImage image;
    image.name = segment.name + "/" + entry.file;
    image.radiance = skydome::ReadRelativeRadiance(entry, spec, flat);
    image.width_px = image.radiance.width_px;
    image.height_px = image.radiance.height_px;
    image.inputs = skydome::MaskInputsFor(spec, entry, skydome::ReadImageInfo(entry.path).stored_type, flat);
    image.elevation_given_deg = ElevationsOf(camera, entry.pose);
    image.inputs.elevation_deg = image.elevation_given_deg;
    PrecomputeColour(image);
    PrecomputeSets(image, ElevationsOf(camera, PoseOf(t.at("true_pose"), image.name + ".true_pose")),
                   horizon_deg);
    const fs::path truth_dir = dir / "truth";
    image.truth_sky = ReadBinaryPng(truth_dir / t.at("labels_sky").get<std::string>(), image.width_px,
                                    image.height_px);
    image.truth_class = ReadBinaryPng(truth_dir / t.at("labels").get<std::string>(), image.width_px,
                                      image.height_px);
    segment.images.push_back(std::move(image));
  }
  return segment;
}

// The sky set (1 = sky) of one setting, by the precomputed inputs; morphology is the only image pass.
std::vector<std::uint8_t> FastSkySet(const TuneImage& image, const SkyMaskOptions& o) {
  const std::size_t n = image.dn_max.size();
  const double full = image.inputs.full_scale_dn;
  const double c_min_dn = o.sky.c_min_fraction * full;
  const std::vector<std::uint8_t>& bloom = image.bloom.at(o.bloom_radius_px);
  std::vector<std::uint8_t> sky(n, 0);
  std::vector<std::uint8_t> colour_rejected(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (image.cut[i] || bloom[i]) continue;
    bool pass = image.dn_max[i] > c_min_dn;
    if (pass) {
      const double grey = o.sky.grey_noise_fraction * full / image.smallest_scale[i];
      const double s = image.spread[i];
      pass = s <= grey || s <= 0.0 || s <= o.sky.neutral_saturation_max * image.brightest[i] ||
             image.ratio[i] < o.sky.c_b;
    }
    sky[i] = pass ? 1 : 0;
    colour_rejected[i] = pass ? 0 : 1;
  }
  skydome::FilterSkyMorphology(sky, image.width_px, image.height_px, o.morphology);
  if (o.morphology.closing_radius_px > 0) {
    const auto closed = skydome::CloseSet(sky, image.width_px, image.height_px,
                                          o.morphology.closing_radius_px);
    for (std::size_t i = 0; i < n; ++i) sky[i] |= closed[i] & colour_rejected[i];
  }
  return sky;
}

Counts CountAgainstTruth(const TuneImage& image, const std::vector<std::uint8_t>& sky) {
  Counts counts;
  for (std::size_t i = 0; i < sky.size(); ++i) {
    if (!image.counted[i]) continue;
    ++counts.counted;
    const bool truth = image.truth_sky[i] != 0;
    const int cls = std::min<int>(image.truth_class[i], kTruthClasses - 1);
    ++counts.class_pixels[cls];
    if (sky[i] && !truth) {
      ++counts.false_sky;
      ++counts.false_by_class[cls];
    }
    if (!sky[i] && truth) ++counts.missed_sky;
  }
  return counts;
}

Score ScoreSetting(const std::vector<TuneSegment>& segments, const SkyMaskOptions& options,
                   double false_weight) {
  Score score;
  score.options = options;
  score.per_segment.resize(segments.size());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const auto& images = segments[s].images;
    std::vector<Counts> per_image(images.size());
    tbb::parallel_for(std::size_t{0}, images.size(), [&](std::size_t k) {
      per_image[k] = CountAgainstTruth(images[k], FastSkySet(images[k], options));
    });
    for (const auto& c : per_image) score.per_segment[s].Add(c);  // fixed order: deterministic
    score.mean_false += score.per_segment[s].FalseRate() / double(segments.size());
    score.mean_missed += score.per_segment[s].MissedRate() / double(segments.size());
  }
  score.cost = score.mean_missed + false_weight * score.mean_false;
  return score;
}

std::string Describe(const SkyMaskOptions& o) {
  char text[200];
  std::snprintf(text, sizeof text, "%5.2f %6.3f %6.3f %5.3f %3d %3d %7.4f %3d", o.sky.c_b,
                o.sky.c_min_fraction, o.sky.grey_noise_fraction, o.sky.neutral_saturation_max,
                o.bloom_radius_px,
                o.morphology.opening_radius_px, o.morphology.min_component_fraction,
                o.morphology.closing_radius_px);
  return text;
}

void PrintHeader() {
  std::printf("%-6s %5s %6s %6s %5s %3s %3s %7s %3s | %8s %8s %8s %8s\n", "rank", "c_b", "c_min",
              "grey", "neut", "blm", "opn", "mincomp", "cls", "cost", "error", "false", "missed");
}

void PrintScore(const std::string& label, const Score& s) {
  std::printf("%-6s %s | %8.5f %8.5f %8.5f %8.5f\n", label.c_str(), Describe(s.options).c_str(),
              s.cost, s.mean_false + s.mean_missed, s.mean_false, s.mean_missed);
}

void PrintPerSegment(const std::vector<TuneSegment>& segments, const Score& s) {
  std::printf("| segment | error | false sky | missed sky |\n| --- | --- | --- | --- |\n");
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Counts& c = s.per_segment[k];
    std::printf("| %s | %.4f | %.4f | %.4f |\n", segments[k].name.c_str(), c.ErrorRate(),
                c.FalseRate(), c.MissedRate());
  }
  std::printf("| mean | %.4f | %.4f | %.4f |\n", s.mean_false + s.mean_missed, s.mean_false,
              s.mean_missed);
}

std::vector<Score> ColourStage(const std::vector<TuneSegment>& segments, const SkyMaskOptions& base,
                               double false_weight) {
  std::vector<Score> scores;
  for (double c_b : kCb)
    for (double c_min : kCMin)
      for (double grey : kGrey)
        for (int bloom : kBloom) {
          SkyMaskOptions o = base;
          o.sky.c_b = c_b;
          o.sky.c_min_fraction = c_min;
          o.sky.grey_noise_fraction = grey;
          o.bloom_radius_px = bloom;
          scores.push_back(ScoreSetting(segments, o, false_weight));
          if (scores.size() % 100 == 0) std::fprintf(stderr, "stage 1: %zu settings\n", scores.size());
        }
  return scores;
}

std::vector<Score> MorphologyStage(const std::vector<TuneSegment>& segments,
                                   const std::vector<Score>& best, double false_weight) {
  std::vector<Score> scores;
  for (const Score& b : best)
    for (int opening : kOpening)
      for (double min_component : kMinComponent)
        for (int closing : kClosing) {
          SkyMaskOptions o = b.options;
          o.morphology.opening_radius_px = opening;
          o.morphology.min_component_fraction = min_component;
          o.morphology.closing_radius_px = closing;
          scores.push_back(ScoreSetting(segments, o, false_weight));
        }
  return scores;
}

void SortByCost(std::vector<Score>& scores) {
  // Stable, so ties keep the grid's order (deterministic).
  std::stable_sort(scores.begin(), scores.end(),
                   [](const Score& a, const Score& b) { return a.cost < b.cost; });
}

void PrintTop(const char* title, const std::vector<Score>& scores, std::size_t top) {
  std::printf("\n%s (%zu settings)\n", title, scores.size());
  PrintHeader();
  for (std::size_t k = 0; k < std::min(top, scores.size()); ++k) {
    PrintScore(std::to_string(k + 1), scores[k]);
  }
}

// The fast path must give ComputeColourSkyMask's sky set exactly: checked at the defaults.
long long CheckFastPath(const std::vector<TuneSegment>& segments,
                        const SkyMaskOptions& defaults = {}) {
  long long differ = 0;
  for (const auto& segment : segments) {
    for (const auto& image : segment.images) {
      const skydome::SkyMask mask = skydome::ComputeColourSkyMask(image.radiance, image.inputs, defaults);
      const auto fast = FastSkySet(image, defaults);
      for (std::size_t i = 0; i < fast.size(); ++i) differ += (fast[i] != 0) != (mask.labels[i] != 0);
    }
  }
  return differ;
}

int RunGrid(const std::vector<TuneSegment>& segments, double false_weight, std::size_t top) {
  const long long differ = CheckFastPath(segments);
  std::printf("fast path vs ComputeColourSkyMask at the defaults: %lld pixels differ\n", differ);
  if (differ != 0) return 1;
  const SkyMaskOptions defaults;
  std::printf("criterion: mean over segments of missed + %.1f x false (shares of counted pixels)\n",
              false_weight);
  std::vector<Score> stage1 = ColourStage(segments, defaults, false_weight);
  SortByCost(stage1);
  PrintTop("stage 1: c_b x c_min x grey x bloom, header morphology", stage1, top);
  std::vector<Score> best1(stage1.begin(), stage1.begin() + std::min<std::size_t>(5, stage1.size()));
  std::vector<Score> stage2 = MorphologyStage(segments, best1, false_weight);
  SortByCost(stage2);
  PrintTop("stage 2: opening x min component x closing, for the 5 best of stage 1", stage2, top);
  const Score& best = stage2.front();
  std::printf("\n");
  PrintHeader();
  PrintScore("best", best);
  PrintScore("header", ScoreSetting(segments, defaults, false_weight));
  std::printf("\nbest, per segment:\n");
  PrintPerSegment(segments, best);
  std::printf("\nheader defaults, per segment:\n");
  PrintPerSegment(segments, ScoreSetting(segments, defaults, false_weight));
  return 0;
}

// The pipeline's count for the regime switch: blue light among the lit pixels (SkyMask).
skydome::BlueSkyCount CountBlueSky(const TuneSegment& segment) {
  skydome::BlueSkyCount count;
  for (const auto& image : segment.images) {
    const skydome::SkyMask mask = skydome::ComputeColourSkyMask(image.radiance, image.inputs, {});
    count.blue_light_pixels += static_cast<long long>(mask.blue_light_pixels);
    count.lit_pixels += static_cast<long long>(mask.lit_pixels);
  }
  return count;
}

SkyMaskOptions WithColour(const skydome::SkyColourOptions& sky) {
  SkyMaskOptions o;
  o.sky = sky;
  return o;
}

// The colour options the pipeline runs a segment of this regime with.
SkyMaskOptions PipelineOptions(skydome::SkyRegime regime, const skydome::SkyRegimeOptions& regimes) {
  return WithColour(skydome::ColourOptionsFor(regime, regimes));
}

// A mask's sky set (every sky label), as the truth counts take it.
std::vector<std::uint8_t> SkySet(const skydome::SkyMask& mask) {
  std::vector<std::uint8_t> sky(mask.labels.size());
  for (std::size_t i = 0; i < sky.size(); ++i) sky[i] = mask.labels[i] != 0;
  return sky;
}

std::vector<double> kSwitch = {0.0001, 0.0003, 0.001, 0.003, 0.01, 0.03};
std::vector<double> kOvercastCb = {-0.9, 0.0, 0.5, 1.0};
std::vector<double> kOvercastCMin = {0.05, 0.08, 0.10, 0.12, 0.15, 0.20, 0.25};
std::vector<double> kOvercastGrey = {0.0};
std::vector<double> kOvercastNeutral = {0.0, 0.05, 0.10, 0.12, 0.14, 0.16, 0.18, 0.20, 0.25, 0.30};

struct RegimeScore {
  double share_switch = 0;
  skydome::SkyColourOptions overcast;
  std::vector<Counts> per_segment;
  std::vector<bool> overcast_segment;
  double cost = 0, mean_false = 0, mean_missed = 0;
};

int RunRegime(std::vector<TuneSegment>& segments, double false_weight, std::size_t top) {
  std::printf("blue-light share (the regime switch's), per segment:\n");
  for (auto& segment : segments) {
    segment.blue = CountBlueSky(segment);
    std::printf("  %-20s %10lld of %10lld lit pixels: %.5f\n", segment.name.c_str(),
                segment.blue.blue_light_pixels, segment.blue.lit_pixels, segment.blue.Share());
  }
  skydome::SkyColourOptions check = skydome::OvercastColourOptions();
  const long long differ = CheckFastPath(segments, WithColour(check));
  std::printf("fast path vs ComputeColourSkyMask at the header's overcast set: %lld pixels differ\n",
              differ);
  if (differ != 0) return 1;
  // Per segment and overcast set, the counts do not depend on the switch: score each set once.
  std::vector<skydome::SkyColourOptions> sets;
  for (double c_b : kOvercastCb)
    for (double c_min : kOvercastCMin)
      for (double grey : kOvercastGrey)
        for (double neutral : kOvercastNeutral) {
          skydome::SkyColourOptions o;
          o.c_b = c_b;
          o.c_min_fraction = c_min;
          o.grey_noise_fraction = grey;
          o.neutral_saturation_max = neutral;
          sets.push_back(o);
        }
  const Score clear = ScoreSetting(segments, SkyMaskOptions{}, false_weight);
  std::vector<Score> overcast(sets.size());
  for (std::size_t k = 0; k < sets.size(); ++k) {
    overcast[k] = ScoreSetting(segments, WithColour(sets[k]), false_weight);
    if ((k + 1) % 50 == 0) std::fprintf(stderr, "regime: %zu of %zu sets\n", k + 1, sets.size());
  }
  std::vector<RegimeScore> scores;
  for (double share_switch : kSwitch) {
    for (std::size_t k = 0; k < sets.size(); ++k) {
      RegimeScore r;
      r.share_switch = share_switch;
      r.overcast = sets[k];
      for (std::size_t s = 0; s < segments.size(); ++s) {
        const bool is_overcast = segments[s].blue.Share() < share_switch;
        const Counts& c = is_overcast ? overcast[k].per_segment[s] : clear.per_segment[s];
        r.per_segment.push_back(c);
        r.overcast_segment.push_back(is_overcast);
        r.mean_false += c.FalseRate() / double(segments.size());
        r.mean_missed += c.MissedRate() / double(segments.size());
      }
      r.cost = r.mean_missed + false_weight * r.mean_false;
      scores.push_back(std::move(r));
    }
  }
  std::stable_sort(scores.begin(), scores.end(),
                   [](const RegimeScore& a, const RegimeScore& b) { return a.cost < b.cost; });
  std::printf("\nclear set everywhere: cost %.5f false %.5f missed %.5f\n", clear.cost,
              clear.mean_false, clear.mean_missed);
  std::printf("\n%-5s %8s %5s %6s %6s %7s | %8s %8s %8s | overcast segments\n", "rank", "switch",
              "c_b", "c_min", "grey", "neutral", "cost", "false", "missed");
  for (std::size_t k = 0; k < std::min(top, scores.size()); ++k) {
    const RegimeScore& r = scores[k];
    std::string which;
    for (std::size_t s = 0; s < segments.size(); ++s) {
      if (r.overcast_segment[s]) which += segments[s].name + " ";
    }
    std::printf("%-5zu %8.4f %5.2f %6.3f %6.3f %7.3f | %8.5f %8.5f %8.5f | %s\n", k + 1,
                r.share_switch, r.overcast.c_b, r.overcast.c_min_fraction,
                r.overcast.grey_noise_fraction, r.overcast.neutral_saturation_max, r.cost,
                r.mean_false, r.mean_missed, which.c_str());
  }
  const RegimeScore& best = scores.front();
  std::printf("\nbest, per segment:\n| segment | regime | error | false sky | missed sky |\n"
              "| --- | --- | --- | --- | --- |\n");
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Counts& c = best.per_segment[s];
    std::printf("| %s | %s | %.4f | %.4f | %.4f |\n", segments[s].name.c_str(),
                best.overcast_segment[s] ? "overcast" : "clear", c.ErrorRate(), c.FalseRate(),
                c.MissedRate());
  }
  std::printf("| mean | | %.4f | %.4f | %.4f |\n", best.mean_false + best.mean_missed,
              best.mean_false, best.mean_missed);
  return 0;
}

double Median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  const auto mid = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// What eq. 1 sees per truth class (counted pixels): brightness, ratio, white-balanced chromaticity.
void PrintClassStats(const TuneSegment& segment) {
  std::printf("%s: per truth class, medians over counted pixels\n", segment.name.c_str());
  std::printf("  %-10s %8s %8s %8s %6s %6s %6s\n", "class", "pixels", "dnmax/fs", "ratio", "r/max",
              "g/max", "b/max");
  for (int cls = 1; cls < kTruthClasses; ++cls) {
    std::vector<double> bright, ratio, r, g, b;
    for (const auto& image : segment.images) {
      for (std::size_t i = 0; i < image.dn_max.size(); ++i) {
        if (!image.counted[i] || image.truth_class[i] != cls) continue;
        bright.push_back(image.dn_max[i] / image.inputs.full_scale_dn);
        ratio.push_back(image.ratio[i]);
        const float* raw = &image.radiance.rgb[3 * i];
        const auto& wb = image.inputs.white_balance;
        const double l[3] = {raw[0] * wb[0], raw[1] * wb[1], raw[2] * wb[2]};
        const double m = std::max({l[0], l[1], l[2], 1e-30});
        r.push_back(l[0] / m);
        g.push_back(l[1] / m);
        b.push_back(l[2] / m);
      }
    }
    if (bright.empty()) continue;
    std::printf("  %-10s %8zu %8.4f %8.3f %6.3f %6.3f %6.3f\n", kClassNames[cls], bright.size(),
                Median(bright), Median(ratio), Median(r), Median(g), Median(b));
  }
}

// The header defaults through the library itself, with the breakdown and optional previews.
int RunEvaluate(const std::vector<TuneSegment>& segments, const fs::path& preview_dir,
                bool class_stats) {
  const skydome::SkyRegimeOptions regimes;
  std::printf("header defaults: clear %s, overcast %s (c_b c_min grey neutral bloom opening mincomp closing),"
              " overcast below a blue-sky share of %g\n",
              Describe(WithColour(regimes.clear)).c_str(),
              Describe(WithColour(regimes.overcast)).c_str(), regimes.overcast_below_blue_share);
  std::printf("| segment | regime | blue share | error | false sky | missed sky | false: building | "
              "window | vegetation | ground | other | blue-sky purity |\n| --- | --- | --- | --- | "
              "--- | --- | --- | --- | --- | --- | --- | --- |\n");
  Counts all;
  for (const auto& segment : segments) {
    if (class_stats) PrintClassStats(segment);
    const skydome::BlueSkyCount blue = CountBlueSky(segment);
    const skydome::SkyRegime regime = skydome::ChooseSkyRegime(blue, regimes);
    const SkyMaskOptions options = PipelineOptions(regime, regimes);
    Counts seg;
    for (const auto& image : segment.images) {
      const skydome::SkyMask mask = skydome::ComputeColourSkyMask(image.radiance, image.inputs, options);
      const std::vector<std::uint8_t> sky = SkySet(mask);
      Counts c = CountAgainstTruth(image, sky);
      for (std::size_t i = 0; i < sky.size(); ++i) {
        if (!image.counted[i] || mask.labels[i] != 2) continue;
        ++c.blue;
        c.blue_true_sky += image.truth_class[i] == 1 ? 1 : 0;
      }
      seg.Add(c);
      if (!preview_dir.empty()) {
        fs::path file = preview_dir / (image.name + ".png");
        fs::create_directories(file.parent_path());
        skydome::WriteMaskPreviewPng(file, mask, &image.radiance);
        std::printf("  %s: error %.4f false %.4f missed %.4f\n", image.name.c_str(), c.ErrorRate(),
                    c.FalseRate(), c.MissedRate());
      }
    }
    all.Add(seg);
    auto share = [&](int cls) { return seg.counted ? double(seg.false_by_class[cls]) / seg.counted : 0.0; };
    std::printf("| %s | %s | %.5f | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.3f |\n",
                segment.name.c_str(), skydome::ToString(regime).c_str(), blue.Share(), seg.ErrorRate(), seg.FalseRate(), seg.MissedRate(), share(4),
                share(5), share(6), share(7), share(8),
                seg.blue ? double(seg.blue_true_sky) / seg.blue : 0.0);
  }
  std::printf("pooled: error %.4f false %.4f missed %.4f over %lld pixels\n", all.ErrorRate(),
              all.FalseRate(), all.MissedRate(), all.counted);
  return 0;
}


// --front: the trade-off curve of the colour thresholds, and other masks placed on it.
std::vector<double> kFrontNeutral = {SkyMaskOptions{}.sky.neutral_saturation_max};

std::vector<Score> FullGrid(const std::vector<TuneSegment>& segments) {
  std::vector<Score> scores;
  for (double c_b : kCb)
    for (double c_min : kCMin)
      for (double grey : kGrey)
        for (double neutral : kFrontNeutral)
          for (int bloom : kBloom)
            for (int opening : kOpening)
              for (double min_component : kMinComponent)
                for (int closing : kClosing) {
                  SkyMaskOptions o;
                  o.sky.c_b = c_b;
                  o.sky.c_min_fraction = c_min;
                  o.sky.grey_noise_fraction = grey;
                  o.sky.neutral_saturation_max = neutral;
                  o.bloom_radius_px = bloom;
                  o.morphology.opening_radius_px = opening;
                  o.morphology.min_component_fraction = min_component;
                  o.morphology.closing_radius_px = closing;
                  scores.push_back(ScoreSetting(segments, o, 0.0));
                  if (scores.size() % 100 == 0) std::fprintf(stderr, "front: %zu settings\n", scores.size());
                }
  return scores;
}

// The pipeline's colour-only masks, per segment: the header sets with the regime it would choose,
// through ComputeColourSkyMask itself (as --evaluate).
std::vector<Counts> PipelineCounts(const std::vector<TuneSegment>& segments,
                                   std::vector<bool>& overcast) {
  const skydome::SkyRegimeOptions regimes;
  std::vector<Counts> per_segment;
  overcast.clear();
  for (const auto& segment : segments) {
    const skydome::SkyRegime regime = skydome::ChooseSkyRegime(CountBlueSky(segment), regimes);
    overcast.push_back(regime == skydome::SkyRegime::kOvercast);
    const SkyMaskOptions options = PipelineOptions(regime, regimes);
    Counts seg;
    for (const auto& image : segment.images) {
      seg.Add(CountAgainstTruth(image, SkySet(skydome::ComputeColourSkyMask(image.radiance, image.inputs, options))));
    }
    per_segment.push_back(seg);
  }
  return per_segment;
}

Counts PooledOver(const std::vector<Counts>& per_segment, const std::vector<std::size_t>& which) {
  Counts all;
  for (std::size_t s : which) all.Add(per_segment[s]);
  return all;
}

// Other masks' counts per source and segment (index into the loaded segments).
using FusedCounts = std::map<std::string, std::map<std::size_t, Counts>>;

FusedCounts ReadFused(const fs::path& file, const std::vector<TuneSegment>& segments) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  std::map<std::string, std::size_t> index_of;
  for (std::size_t s = 0; s < segments.size(); ++s) index_of[segments[s].name] = s;
  FusedCounts fused;
  std::string line;
  for (int row = 1; std::getline(in, line); ++row) {
    if (line.empty() || line.rfind("source,", 0) == 0) continue;
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (start <= line.size()) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      cells.push_back(line.substr(start, comma - start));
      start = comma + 1;
    }
    const std::string where = file.string() + ":" + std::to_string(row);
    if (cells.size() != 5) throw std::runtime_error(where + ": not source,segment,counted,false_px,missed_px");
    if (!index_of.count(cells[1])) throw std::runtime_error(where + ": segment " + cells[1] + " not loaded");
    Counts c;
    try {
      c.counted = std::stoll(cells[2]);
      c.false_sky = std::stoll(cells[3]);
      c.missed_sky = std::stoll(cells[4]);
    } catch (const std::exception&) {
      throw std::runtime_error(where + ": counted, false_px, missed_px must be integers");
    }
    fused[cells[0]][index_of[cells[1]]] = c;
  }
  return fused;
}

// Segments grouped for the table: all of them, then per preset (the name less its "_sN").
std::vector<std::pair<std::string, std::vector<std::size_t>>> TableGroups(
    const std::vector<TuneSegment>& segments) {
  std::vector<std::pair<std::string, std::vector<std::size_t>>> groups = {{"pooled", {}}};
  for (std::size_t s = 0; s < segments.size(); ++s) {
    groups[0].second.push_back(s);
    const std::string& name = segments[s].name;
    const std::size_t cut = name.rfind("_s");
    const std::string preset = cut == std::string::npos ? name : name.substr(0, cut);
    auto it = std::find_if(groups.begin() + 1, groups.end(), [&](const auto& g) { return g.first == preset; });
    if (it == groups.end()) groups.push_back({preset, {s}});
    else it->second.push_back(s);
  }
  if (groups.size() == 2 && groups[1].second.size() == segments.size()) groups.pop_back();
  return groups;
}

std::vector<skydome::bench::TradeOff> TradeOffs(const std::vector<Score>& grid,
                                                const std::vector<std::size_t>& which) {
  std::vector<skydome::bench::TradeOff> points;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const Counts c = PooledOver(grid[k].per_segment, which);
    points.push_back({c.FalseRate(), c.MissedRate(), k});
  }
  return points;
}

std::string Percent(double share, int decimals) {
  if (std::isnan(share)) return "none";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, 100.0 * share);
  return text;
}

std::string Ratio(double colour, double other) {
  if (std::isnan(colour)) return "-";
  if (other <= 0.0) return colour > 0.0 ? "inf" : "1";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", colour / other);
  return text;
}

// The colour settings' trade-off over some segments: one setting for all of them, and (the
// pipeline's two regimes) one setting for the segments it classes clear and another for those it
// classes overcast, each free in the grid.
struct ColourCurve {
  std::vector<skydome::bench::TradeOff> one_setting;  // every setting
  std::vector<skydome::bench::TradeOff> per_regime;   // the front; index clear, second_index overcast
};

ColourCurve CurveOver(const std::vector<Score>& grid, const std::vector<std::size_t>& which,
                      const std::vector<bool>& overcast, const std::vector<Counts>& pipeline) {
  ColourCurve curve;
  curve.one_setting = TradeOffs(grid, which);
  std::vector<std::size_t> clear_part, overcast_part;
  for (std::size_t s : which) (overcast[s] ? overcast_part : clear_part).push_back(s);
  if (clear_part.empty() || overcast_part.empty()) {
    curve.per_regime = skydome::bench::ParetoFront(curve.one_setting);
    for (auto& p : curve.per_regime) p.second_index = p.index;
    return curve;
  }
  curve.per_regime = skydome::bench::CombineFronts(
      skydome::bench::ParetoFront(TradeOffs(grid, clear_part)), double(PooledOver(pipeline, clear_part).counted),
      skydome::bench::ParetoFront(TradeOffs(grid, overcast_part)),
      double(PooledOver(pipeline, overcast_part).counted));
  return curve;
}

// "false / missed bounds" of masks with shares (f, m) on a curve: three table cells.
std::string AgainstCurve(const std::vector<skydome::bench::TradeOff>& points, double f, double m) {
  const double colour_false = skydome::bench::LeastFalseAtMissedAtMost(points, m);
  const double colour_missed = skydome::bench::LeastMissedAtFalseAtMost(points, f);
  return Percent(colour_false, 4) + " | " + Ratio(colour_false, f) + " | " + Percent(colour_missed, 2);
}

// The settings behind the bounds (stderr).
void PrintBoundSettings(const std::string& masks, const std::vector<skydome::bench::TradeOff>& points,
                        double f, double m, const std::vector<Score>& grid, bool pair) {
  const double colour_false = skydome::bench::LeastFalseAtMissedAtMost(points, m);
  const double colour_missed = skydome::bench::LeastMissedAtFalseAtMost(points, f);
  auto describe = [&](const skydome::bench::TradeOff& p) {
    std::string text = Describe(grid[p.index].options);
    if (pair) text = "clear " + text + ", overcast " + Describe(grid[p.second_index].options);
    return text;
  };
  for (const auto& p : points) {
    if (p.false_sky == colour_false && p.missed_sky <= m) {
      std::fprintf(stderr, "  %s: least false at missed <= %s %%%s: %s\n", masks.c_str(),
                   Percent(m, 2).c_str(), pair ? " (per regime)" : "", describe(p).c_str());
      break;
    }
  }
  for (const auto& p : points) {
    if (p.missed_sky == colour_missed && p.false_sky <= f) {
      std::fprintf(stderr, "  %s: least missed at false <= %s %%%s: %s\n", masks.c_str(),
                   Percent(f, 4).c_str(), pair ? " (per regime)" : "", describe(p).c_str());
      break;
    }
  }
}

// One table row: masks with (false, missed) against the colour settings' curves.
void PrintAgainstFront(const std::string& group, const std::string& masks, const Counts& c,
                       const ColourCurve& curve, const std::vector<Score>& grid) {
  const double f = c.FalseRate(), m = c.MissedRate();
  std::printf("| %s | %s | %s | %s | %s | %s |\n", group.c_str(), masks.c_str(), Percent(f, 4).c_str(),
              Percent(m, 2).c_str(), AgainstCurve(curve.one_setting, f, m).c_str(),
              AgainstCurve(curve.per_regime, f, m).c_str());
  PrintBoundSettings(group + ", " + masks, curve.one_setting, f, m, grid, false);
  PrintBoundSettings(group + ", " + masks, curve.per_regime, f, m, grid, true);
}

void WriteFrontCsv(const fs::path& file, const std::vector<Score>& grid,
                   const std::vector<std::size_t>& all, const std::vector<bool>& on_front,
                   const std::vector<skydome::bench::TradeOff>& per_regime, const Counts& pipeline,
                   const FusedCounts& fused) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  out << "group,label,index,c_b,c_min,grey,neutral,bloom,opening,min_component,closing,counted,"
         "false_px,missed_px,false_sky_pct,missed_sky_pct,on_front\n";
  char text[400];
  auto counts = [&](const Counts& c) {
    std::snprintf(text, sizeof text, "%lld,%lld,%lld,%.6g,%.6g", c.counted, c.false_sky, c.missed_sky,
                  100.0 * c.FalseRate(), 100.0 * c.MissedRate());
    return std::string(text);
  };
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const SkyMaskOptions& o = grid[k].options;
    std::snprintf(text, sizeof text, "colour grid,,%zu,%g,%g,%g,%g,%d,%d,%g,%d,", k, o.sky.c_b,
                  o.sky.c_min_fraction, o.sky.grey_noise_fraction, o.sky.neutral_saturation_max,
                  o.bloom_radius_px, o.morphology.opening_radius_px,
                  o.morphology.min_component_fraction, o.morphology.closing_radius_px);
    out << text << counts(PooledOver(grid[k].per_segment, all)) << "," << (on_front[k] ? 1 : 0) << "\n";
  }
  for (const auto& p : per_regime) {  // shares only: the pair's counts are not one setting's
    std::snprintf(text, sizeof text, "colour front per regime,,%zu+%zu,,,,,,,,,,,,%.6g,%.6g,1\n", p.index,
                  p.second_index, 100.0 * p.false_sky, 100.0 * p.missed_sky);
    out << text;
  }
  out << "colour default,default,,,,,,,,,,";
  out << counts(pipeline) << ",\n";
  for (const auto& [source, per_segment] : fused) {
    Counts c;
    for (const auto& [s, counts_s] : per_segment) c.Add(counts_s);
    out << source << "," << source << ",,,,,,,,,," << counts(c) << ",\n";
  }
}

void WritePerSegmentCsv(const fs::path& file, const std::vector<TuneSegment>& segments,
                        const std::vector<Score>& grid) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  out << "index,segment,counted,false_px,missed_px\n";
  for (std::size_t k = 0; k < grid.size(); ++k) {
    for (std::size_t s = 0; s < segments.size(); ++s) {
      const Counts& c = grid[k].per_segment[s];
      out << k << "," << segments[s].name << "," << c.counted << "," << c.false_sky << ","
          << c.missed_sky << "\n";
    }
  }
}

int RunFront(const std::vector<TuneSegment>& segments, const fs::path& csv,
             const fs::path& per_segment_csv, const fs::path& fused_csv) {
  const long long differ = CheckFastPath(segments);
  std::printf("fast path vs ComputeColourSkyMask at the defaults: %lld pixels differ\n", differ);
  if (differ != 0) return 1;
  const FusedCounts fused = fused_csv.empty() ? FusedCounts{} : ReadFused(fused_csv, segments);
  const std::vector<Score> grid = FullGrid(segments);
  std::vector<bool> overcast;
  const std::vector<Counts> pipeline = PipelineCounts(segments, overcast);
  const auto groups = TableGroups(segments);
  const std::vector<std::size_t>& all = groups.front().second;
  // The other masks must count the pixels the tuner counts (same truth horizon, same overexposure).
  for (const auto& [source, per_segment] : fused) {
    for (const auto& [s, c] : per_segment) {
      if (c.counted != pipeline[s].counted) {
        std::printf("warning: %s on %s counts %lld pixels, the tuner %lld\n", source.c_str(),
                    segments[s].name.c_str(), c.counted, pipeline[s].counted);
      }
    }
  }
  const auto points = TradeOffs(grid, all);
  const auto front = skydome::bench::ParetoFront(points);
  std::vector<bool> on_front(grid.size(), false);
  for (const auto& p : front) on_front[p.index] = true;
  std::printf("\n%zu settings, %zu on the pooled front (c_b c_min grey neutral bloom opening mincomp closing):\n",
              grid.size(), front.size());
  std::printf("| setting | false sky %% | missed sky %% |\n| --- | --- | --- |\n");
  for (const auto& p : front) {
    std::printf("| %s | %s | %s |\n", Describe(grid[p.index].options).c_str(),
                Percent(p.false_sky, 4).c_str(), Percent(p.missed_sky, 2).c_str());
  }
  std::printf("\nregimes the pipeline chooses (per regime: one setting each):");
  for (std::size_t s = 0; s < segments.size(); ++s) {
    std::printf(" %s %s", segments[s].name.c_str(), overcast[s] ? "overcast" : "clear");
  }
  const ColourCurve pooled = CurveOver(grid, all, overcast, pipeline);
  std::printf("\n%zu points on the pooled front per regime\n", pooled.per_regime.size());
  std::printf("\nColour: least false sky at missed <= the masks' (ratio: that / the masks' false "
              "sky), least missed sky at false <= the masks'; one setting for all segments, then "
              "one per regime. Shares of the counted pixels, %%.\n\n"
              "| segments | masks | false sky | missed sky | one setting: least false | ratio | "
              "least missed | per regime: least false | ratio | least missed |\n"
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const auto& [group, which] : groups) {
    const ColourCurve curve = CurveOver(grid, which, overcast, pipeline);
    PrintAgainstFront(group, "colour default", PooledOver(pipeline, which), curve, grid);
    for (const auto& [source, per_segment] : fused) {
      Counts c;
      bool complete = true;
      for (std::size_t s : which) {
        if (per_segment.count(s)) c.Add(per_segment.at(s));
        else complete = false;
      }
      if (complete) PrintAgainstFront(group, source, c, curve, grid);
    }
  }
  WriteFrontCsv(csv, grid, all, on_front, pooled.per_regime, PooledOver(pipeline, all), fused);
  if (!per_segment_csv.empty()) WritePerSegmentCsv(per_segment_csv, segments, grid);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  double false_weight = 5.0;
  std::size_t top = 15;
  int threads = 2;
  bool evaluate = false;
  bool regime = false;
  bool class_stats = false;
  fs::path preview_dir, front_csv, per_segment_csv, fused_csv;
  std::vector<fs::path> dirs;
  try {
    for (int k = 1; k < argc; ++k) {
      const std::string arg = argv[k];
      auto next = [&]() -> std::string {
        if (k + 1 >= argc) throw std::runtime_error(arg + " needs a value");
        return argv[++k];
      };
      if (arg == "--false-weight") false_weight = std::stod(next());
      else if (arg == "--top") top = std::stoul(next());
      else if (arg == "--threads") threads = std::stoi(next());
      else if (arg == "--evaluate") evaluate = true;
      else if (arg == "--regime") regime = true;
      else if (arg == "--switch") kSwitch = ParseList<double>(next());
      else if (arg == "--neutral") kOvercastNeutral = kFrontNeutral = ParseList<double>(next());
      else if (arg == "--front") front_csv = next();
      else if (arg == "--per-segment") per_segment_csv = next();
      else if (arg == "--fused") fused_csv = next();
      else if (arg == "--class-stats") class_stats = true;
      else if (arg == "--c-b") kCb = kOvercastCb = ParseList<double>(next());
      else if (arg == "--c-min") kCMin = kOvercastCMin = ParseList<double>(next());
      else if (arg == "--grey") kGrey = kOvercastGrey = ParseList<double>(next());
      else if (arg == "--bloom") kBloom = ParseList<int>(next());
      else if (arg == "--opening") kOpening = ParseList<int>(next());
      else if (arg == "--min-component") kMinComponent = ParseList<double>(next());
      else if (arg == "--closing") kClosing = ParseList<int>(next());
      else if (arg == "--preview-dir") preview_dir = next();
      else if (arg.rfind("--", 0) == 0) throw std::runtime_error("unknown option " + arg);
      else dirs.emplace_back(arg);
    }
    if (dirs.empty()) throw std::runtime_error("no segment folder given");
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::max(1, threads));
    std::vector<TuneSegment> segments;
    for (const auto& dir : dirs) {
      segments.push_back(LoadSegment(dir));
      std::fprintf(stderr, "loaded %s (%zu images)\n", dir.c_str(), segments.back().images.size());
    }
    if (evaluate) return RunEvaluate(segments, preview_dir, class_stats);
    if (!front_csv.empty()) return RunFront(segments, front_csv, per_segment_csv, fused_csv);
    if (regime) return RunRegime(segments, false_weight, top);
    return RunGrid(segments, false_weight, top);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_tune_colour_masks: %s\n", e.what());
    return 2;
  }
}
