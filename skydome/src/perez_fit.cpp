// The Ceres fit of the Perez model: problem set-up, multi-start solve, covariance, report.
#include "skydome/sky/perez_fit.hpp"
#include "skydome/sky/perez_sky_radiance.hpp"

#include <ceres/ceres.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/sky/cie_standard_skies.hpp"
#include "perez_costs.hpp"
#include "sky_sample_checks.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
// Box bounds of the fitted shape block (a, log(-b), c, log(-d), e). |b| >= 0.15, the steepest
// gradation of the CIE standard (group VI), keeps the horizon within 1 / (1 - exp(-0.15)) = 7.18
// times the zenith where a >= -1: with a -> -1 and b -> 0 the gradation tends to -b / cos theta,
// which sky seen only near the zenith (a canyon, a cloud gap) cannot tell from a real sky, and whose
// horizon is thousands of times the zenith (docs/perez_fit.md, "The gradation's bound"). Below
// a = -1 the zenith gradation's floor (kMinZenithGradation) keeps the same 7.18; the box on a is then
// as loose as c's and e's, which only keep the solver out of overflow.
constexpr double kLowerABox = -1.0;
constexpr double kLowerALoose = -100.0;
const double kLower[5] = {kLowerABox, std::log(kPerezMinGradationSteepness), -100.0, -9.2, -100.0};  // -9.2: |d| >= 1e-4
constexpr double kUpper[5] = {100.0, 4.6, 100.0, 4.6, 100.0};  // 4.6: |b|, |d| <= 100
// The indicatrix must stay above this on the sky's gamma range (penalty, see docs/perez_fit.md).
constexpr double kMinIndicatrix = 1e-3;
constexpr int kPenaltyGammaCount = 181;
// The zenith's gradation 1 + a exp(b), the hemisphere's lowest for a < 0 (exp(b / cos theta) falls
// with theta), stays above the b bound's own zenith at a = -1: the horizon within 7.18 zeniths.
const double kMinZenithGradation = 1.0 - std::exp(-kPerezMinGradationSteepness);

// A penalty is soft: at the optimum the zenith gradation sits within about (data gradient) / 1e3
// of its floor, on either side, not within the boxes' 1e-6.
constexpr double kZenithFloorReportTolerance = 1e-3;

double LowerBound(int i, const PerezFitOptions& o) {
  if (i == 0 && o.gradation_guard == PerezGradationGuard::kZenithFloor) return kLowerALoose;
  return kLower[i];
}

template <typename T>
PerezCoefficients<T> CoefficientsFromShape(const T* shape) {
  using std::exp;
  return {shape[0], -exp(shape[1]), shape[2], -exp(shape[3]), shape[4]};
}

struct SampleResidual {
  double cos_zenith, gamma_rad, sun_zenith_rad, observed, factor;  // factor = sqrt(w) / scale
  template <typename T>
  bool operator()(const T* shape, const T* log_lz, T* residual) const {
    using std::exp;
    const T model = exp(log_lz[0]) *
                    PerezRelativeToZenith(CoefficientsFromShape(shape), cos_zenith, gamma_rad, sun_zenith_rad);
    residual[0] = (model - T(observed)) * T(factor);
    return true;
  }
};

struct Prepared {
  int horizon_guard_rows = 0;
  struct Row {
    double cos_zenith, gamma_rad, weight;
    Eigen::Vector3d observed, scale;
    sky_internal::PerezSampleGeometry geometry;  // the cost functions' constants, made once
  };
  std::vector<Row> rows;
  double sun_zenith_rad = 0;
  double gamma_max_rad = kPi;
};

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

Prepared Prepare(const std::vector<SkySample>& samples, const Eigen::Vector3d& sun_dir_enu,
                 bool reliable_only) {
  if (!sun_dir_enu.allFinite() || sun_dir_enu.squaredNorm() == 0) {
    throw InputError("FitPerezSky: the sun direction must be finite and non-zero");
  }
  const Eigen::Vector3d sun = sun_dir_enu.normalized();
  Prepared p;
  p.sun_zenith_rad = std::atan2(std::hypot(sun.x(), sun.y()), sun.z());
  p.gamma_max_rad = std::min(kPi, kPi / 2 + p.sun_zenith_rad);
  double weight_sum = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SkySample& s = samples[i];
    detail::CheckSkySample(s, i, "FitPerezSky");
    if (!detail::IsUpperHemisphere(s) || (reliable_only && !s.reliable)) continue;
    const Eigen::Vector3d d = s.dir_enu.normalized();
    // atan2 of |cross| and dot keeps gamma precise near the sun, where acos would not.
    const double gamma = std::atan2(d.cross(sun).norm(), d.dot(sun));
    p.rows.push_back({d.z(), gamma, s.weight, s.rgb.cast<double>(), Eigen::Vector3d::Zero(),
                      sky_internal::PerezSampleGeometry(d.z(), gamma, p.sun_zenith_rad)});
    if (d.z() < kPerezMinCosZenith) ++p.horizon_guard_rows;
    weight_sum += s.weight;
  }
  if (p.rows.size() < 6)
    throw InputError("FitPerezSky: fewer than 6 usable samples (reliable, above the horizon)");
  Eigen::Vector3d floor;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> positive;
    for (const auto& r : p.rows) {
      if (r.observed[c] > 0) positive.push_back(r.observed[c]);
    }
    if (positive.empty()) throw InputError("FitPerezSky: channel " + std::to_string(c) + " is zero everywhere");
    floor[c] = 1e-3 * Median(positive);
  }
  const double mean_weight = weight_sum / static_cast<double>(p.rows.size());
  for (auto& r : p.rows) {
    r.weight /= mean_weight;
    r.scale = r.observed.cwiseMax(floor);
  }
  return p;
}

// The parameter blocks of one problem: the shape and one log Lz per fitted channel.
struct Blocks {
  std::array<double, 5> shape{};
  std::array<double, 3> log_lz{};
};

std::unique_ptr<ceres::LossFunction> MakeLoss(const PerezFitOptions& o) {
  switch (o.loss) {
    case PerezFitLoss::kHuber: return std::make_unique<ceres::HuberLoss>(o.loss_scale);
    case PerezFitLoss::kCauchy: return std::make_unique<ceres::CauchyLoss>(o.loss_scale);
    case PerezFitLoss::kL2: break;
  }
  return nullptr;
}

// Builds the problem over `channels` (one channel, or all three for a shared shape).
void BuildProblem(const Prepared& p, const std::vector<int>& channels, const PerezFitOptions& o,
                  ceres::LossFunction* loss, sky_internal::PerezShapeCache& cache, Blocks& b, ceres::Problem& problem) {
  for (int c : channels) {
    for (const auto& r : p.rows) {
      auto* cost =
          new sky_internal::PerezSampleCost(r.geometry, r.observed[c], std::sqrt(r.weight) / r.scale[c], &cache);
      problem.AddResidualBlock(cost, loss, b.shape.data(), &b.log_lz[c]);
    }
  }
  for (int j = 0; j < kPenaltyGammaCount; ++j) {
    const double gamma = p.gamma_max_rad * j / (kPenaltyGammaCount - 1);
    problem.AddResidualBlock(
        new sky_internal::IndicatrixPenaltyCost(gamma, kMinIndicatrix, o.positivity_weight, &cache), nullptr,
        b.shape.data());
  }
  if (o.gradation_guard == PerezGradationGuard::kZenithFloor) {
    problem.AddResidualBlock(
        new sky_internal::GradationPenaltyCost(kMinZenithGradation, o.positivity_weight, &cache), nullptr,
        b.shape.data());
  }
  for (int i = 0; i < 5; ++i) {
    problem.SetParameterLowerBound(b.shape.data(), i, LowerBound(i, o));
    problem.SetParameterUpperBound(b.shape.data(), i, kUpper[i]);
  }
}

ceres::Problem::Options ProblemOptions() {
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return po;
}

// Closed-form Lz of a fixed shape for the relative residuals: min sum w ((s m - y) / scale)^2.
double StartLogLz(const Prepared& p, const PerezCoefficients<double>& k, int c) {
  double num = 0, den = 0;
  for (const auto& r : p.rows) {
    const double m = PerezRelativeToZenith(k, r.cos_zenith, r.gamma_rad, p.sun_zenith_rad) / r.scale[c];
    num += r.weight * m * r.observed[c] / r.scale[c];
    den += r.weight * m * m;
  }
  const double s = den > 0 ? num / den : 0;
  if (s > 0 && std::isfinite(s)) return std::log(s);
  std::vector<double> scales;
  for (const auto& r : p.rows) scales.push_back(r.scale[c]);
  return std::log(Median(scales));
}

Blocks StartBlocks(const Prepared& p, const PerezStart& start, const std::vector<int>& channels,
                   const PerezFitOptions& o) {
  Blocks b;
  const auto& k = start.k;
  if (!(k.b < 0) || !(k.d < 0) || !std::isfinite(k.a + k.c + k.e)) {
    throw InputError("FitPerezSky: start '" + start.name + "' must have finite coefficients, b < 0 and d < 0");
  }
  b.shape = {k.a, std::log(-k.b), k.c, std::log(-k.d), k.e};
  for (int i = 0; i < 5; ++i) b.shape[i] = std::clamp(b.shape[i], LowerBound(i, o), kUpper[i]);
  const PerezCoefficients<double> clamped = CoefficientsFromShape(b.shape.data());
  for (int c : channels) b.log_lz[c] = StartLogLz(p, clamped, c);
  return b;
}

struct Solved {
  Blocks blocks;
  double cost = 0;
  int iterations = 0;
  bool converged = false;
};

Solved Solve(const Prepared& p, const std::vector<int>& channels, const Blocks& start, int max_iterations,
             const PerezFitOptions& o) {
  Solved out;
  out.blocks = start;
  const auto loss = MakeLoss(o);
  sky_internal::PerezShapeCache cache(p.sun_zenith_rad);  // before the problem: its costs point to it
  ceres::Problem problem(ProblemOptions());
  BuildProblem(p, channels, o, loss.get(), cache, out.blocks, problem);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = max_iterations;
  so.num_threads = 1;  // determinism: parallelism is over the starts, never inside a solve
  so.function_tolerance = 1e-15;
  so.gradient_tolerance = 1e-15;
  so.parameter_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.cost = summary.final_cost;
  out.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  if (!std::isfinite(out.cost)) out.cost = std::numeric_limits<double>::infinity();
  return out;
}

// sigma^2 (J^T J)^-1 in the fitted parametrisation of (log Lz_c, shape), mapped to (Lz, a..e).
bool Covariance(const Prepared& p, const std::vector<int>& channels, const PerezFitOptions& o, Blocks b, int c,
                Eigen::Matrix<double, 6, 6>& out) {
  const auto loss = MakeLoss(o);
  sky_internal::PerezShapeCache cache(p.sun_zenith_rad);  // before the problem: its costs point to it
  ceres::Problem problem(ProblemOptions());
  BuildProblem(p, channels, o, loss.get(), cache, b, problem);
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = 0;
  co.min_reciprocal_condition_number = 1e-14;
  co.num_threads = 1;
  ceres::Covariance covariance(co);
  std::vector<std::pair<const double*, const double*>> pairs = {
      {&b.log_lz[c], &b.log_lz[c]}, {&b.log_lz[c], b.shape.data()}, {b.shape.data(), b.shape.data()}};
  if (!covariance.Compute(pairs, &problem)) return false;
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> x_cov;
  if (!covariance.GetCovarianceMatrix({&b.log_lz[c], b.shape.data()}, x_cov.data())) return false;
  // Residual variance from the plain data residuals, n - p degrees of freedom.
  const PerezCoefficients<double> k = CoefficientsFromShape(b.shape.data());
  double rr = 0;
  for (int ch : channels) {
    for (const auto& r : p.rows) {
      const double m =
          std::exp(b.log_lz[ch]) * PerezRelativeToZenith(k, r.cos_zenith, r.gamma_rad, p.sun_zenith_rad);
      rr += r.weight * std::pow((m - r.observed[ch]) / r.scale[ch], 2);
    }
  }
  const double dof = double(p.rows.size() * channels.size()) - double(5 + channels.size());
  if (!(dof > 0)) return false;
  Eigen::Matrix<double, 6, 1> x;
  x << b.log_lz[c], b.shape[0], b.shape[1], b.shape[2], b.shape[3], b.shape[4];
  const Eigen::Matrix<double, 6, 1> q = PerezParametersFromFitted(x);
  const Eigen::Matrix<double, 6, 1> jacobian_diag(q[0], 1.0, q[2], 1.0, q[4], 1.0);  // d q / d x
  out =
      (rr / dof) * jacobian_diag.asDiagonal() * Eigen::Matrix<double, 6, 6>(x_cov) * jacobian_diag.asDiagonal();
  return out.allFinite();
}

// The guards that acted at the solution (see PerezChannelFit).
void RecordGuards(const Prepared& p, const Blocks& b, const PerezFitOptions& o, PerezChannelFit& f) {
  static const char* kNames[5] = {"a", "log(-b)", "c", "log(-d)", "e"};
  for (int i = 0; i < 5; ++i) {
    if (b.shape[i] <= LowerBound(i, o) + 1e-6 || b.shape[i] >= kUpper[i] - 1e-6)
      f.parameters_at_bound.push_back(kNames[i]);
  }
  const PerezCoefficients<double> k = CoefficientsFromShape(b.shape.data());
  if (o.gradation_guard == PerezGradationGuard::kZenithFloor && 1.0 + k.a * std::exp(k.b) <= kMinZenithGradation + kZenithFloorReportTolerance)
    f.parameters_at_bound.push_back("1 + a exp(b)");
  for (int j = 0; j < kPenaltyGammaCount; ++j) {
    const double gamma = p.gamma_max_rad * j / (kPenaltyGammaCount - 1);
    if (PerezIndicatrix(k, gamma) < kMinIndicatrix) ++f.positivity_penalty_points;
  }
}

double RmsRelative(const Prepared& p, const PerezChannelFit& f, int c) {
  double rr = 0, w = 0;
  for (const auto& r : p.rows) {
    const double m = f.lz * PerezRelativeToZenith(f.k, r.cos_zenith, r.gamma_rad, p.sun_zenith_rad);
    rr += r.weight * std::pow((m - r.observed[c]) / r.scale[c], 2);
    w += r.weight;
  }
  return std::sqrt(rr / w);
}

void CheckOptions(const PerezFitOptions& o) {
  if (!(o.loss_scale > 0) || !std::isfinite(o.loss_scale) || o.max_iterations < 1 || o.num_threads < 1 ||
      !(o.positivity_weight > 0) || o.screen_iterations < 1 || o.finalists < 1) {
    throw InputError("PerezFitOptions: loss_scale and positivity_weight must be > 0, max_iterations, "
                     "screen_iterations, finalists and num_threads >= 1");
  }
}

}  // namespace

std::vector<PerezStart> DefaultPerezStarts() {
  // The 15 CIE standard skies as Perez shapes (cie_standard_skies.hpp), then a clear sky away
  // from the bound a = -1, so that one start sits in the interior.
  std::vector<PerezStart> starts;
  for (int type = 1; type <= kCieSkyTypeCount; ++type) {
    starts.push_back({"cie-" + std::to_string(type), CiePerezCoefficients(type)});
  }
  starts.push_back({"default-clear", {-0.8, -0.35, 8.0, -2.5, 0.4}});
  return starts;
}

Eigen::Matrix<double, 6, 1> PerezParametersFromFitted(const Eigen::Matrix<double, 6, 1>& x) {
  Eigen::Matrix<double, 6, 1> p;
  p << std::exp(x[0]), x[1], -std::exp(x[2]), x[3], -std::exp(x[4]), x[5];
  return p;
}

Eigen::Matrix<double, 6, 1> PerezFittedFromParameters(const Eigen::Matrix<double, 6, 1>& p) {
  if (!(p[0] > 0) || !(p[2] < 0) || !(p[4] < 0)) {
    throw InputError("PerezFittedFromParameters: needs Lz > 0, b < 0 and d < 0");
  }
  Eigen::Matrix<double, 6, 1> x;
  x << std::log(p[0]), p[1], std::log(-p[2]), p[3], std::log(-p[4]), p[5];
  return x;
}

PerezModelDerivative PerezModelAutoDiff(const Eigen::Matrix<double, 6, 1>& x, double cos_zenith,
                                        double gamma_rad, double sun_zenith_rad) {
  using Jet = ceres::Jet<double, 6>;
  Jet log_lz(x[0], 0);
  Jet shape[5];
  for (int i = 0; i < 5; ++i) shape[i] = Jet(x[i + 1], i + 1);
  const SampleResidual r{cos_zenith, gamma_rad, sun_zenith_rad, 0.0, 1.0};
  Jet value;
  r(shape, &log_lz, &value);
  PerezModelDerivative d;
  d.value = value.a;
  d.gradient = value.v;
  return d;
}

Eigen::Matrix<double, 6, 1> PerezChannelFit::StandardDeviations() const {
  return covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
}

PerezFitResult FitPerezSky(const std::vector<SkySample>& samples, const Eigen::Vector3d& sun_dir_enu,
                           const PerezFitOptions& options) {
  CheckOptions(options);
  const Prepared p = Prepare(samples, sun_dir_enu, options.reliable_only);
  const std::vector<PerezStart> starts = options.starts.empty() ? DefaultPerezStarts() : options.starts;
  // The jobs: (channel group, start); a shared shape has one group of three channels.
  std::vector<std::vector<int>> groups;
  if (options.shared_shape) {
    groups = {{0, 1, 2}};
  } else {
    groups = {{0}, {1}, {2}};
  }
  const std::size_t n_starts = starts.size();
  const std::size_t job_count = groups.size() * n_starts;
  std::vector<Solved> screened(job_count), solved(job_count);
  // In the caller's arena when it has the threads asked for (a run's, where the bags' fits go
  // side by side: their starts share the run's threads instead of each fit adding an arena).
  tbb::task_arena own_arena(options.num_threads);
  const auto in_arena = [&](const auto& work) {
    if (tbb::this_task_arena::max_concurrency() == options.num_threads) {
      work();
    } else {
      own_arena.execute(work);
    }
  };
  // Stage 1: every start for a few iterations; stage 2: the best `finalists` of each group to the
  // end. Picks are by cost in start order, so they do not depend on the thread count.
  in_arena([&] {
    tbb::parallel_for(std::size_t{0}, job_count, [&](std::size_t j) {
      const auto& group = groups[j / n_starts];
      screened[j] = Solve(p, group, StartBlocks(p, starts[j % n_starts], group, options),
                          std::min(options.screen_iterations, options.max_iterations), options);
    });
  });
  std::vector<bool> finalist(job_count, false);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<std::size_t> order(n_starts);
    for (std::size_t s = 0; s < n_starts; ++s) order[s] = g * n_starts + s;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t l, std::size_t r) { return screened[l].cost < screened[r].cost; });
    for (std::size_t s = 0; s < std::min<std::size_t>(options.finalists, n_starts); ++s)
      finalist[order[s]] = true;
  }
  in_arena([&] {
    tbb::parallel_for(std::size_t{0}, job_count, [&](std::size_t j) {
      if (!finalist[j]) return;
      solved[j] = Solve(p, groups[j / n_starts], screened[j].blocks, options.max_iterations, options);
      solved[j].iterations += screened[j].iterations;
    });
  });
  PerezFitResult result;
  result.sun_dir_enu = sun_dir_enu.normalized();
  result.shared_shape = options.shared_shape;
  result.horizon_guard_samples = p.horizon_guard_rows;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::size_t best = job_count;
    for (std::size_t j = g * n_starts; j < (g + 1) * n_starts; ++j) {
      if (finalist[j] && (best == job_count || solved[j].cost < solved[best].cost)) best = j;
    }
    const Solved& w = solved[best];
    for (int c : groups[g]) {
      PerezChannelFit& f = result.channels[c];
      f.lz = std::exp(w.blocks.log_lz[c]);
      f.k = CoefficientsFromShape(w.blocks.shape.data());
      f.final_cost = w.cost;
      f.iterations = w.iterations;
      f.converged = w.converged;
      f.start_name = starts[best % starts.size()].name;
      f.sample_count = static_cast<int>(p.rows.size());
      f.rms_relative = RmsRelative(p, f, c);
      RecordGuards(p, w.blocks, options, f);
      if (options.compute_covariance)
        f.covariance_ok = Covariance(p, groups[g], options, w.blocks, c, f.covariance);
      if (!f.covariance_ok) f.covariance.setZero();
    }
  }
  return result;
}

Eigen::Vector3d PerezFitResult::RadianceEnu(const Eigen::Vector3d& dir_enu) const {
  return PerezSkyRadiance(*this)(dir_enu);
}

bool PerezFitResult::Usable() const {
  for (const PerezChannelFit& c : channels) {
    const PerezCoefficients<double>& k = c.k;
    if (!std::isfinite(c.lz) || !(c.lz > 0) || !std::isfinite(k.a) || !std::isfinite(k.b) || !std::isfinite(k.c) ||
        !std::isfinite(k.d) || !std::isfinite(k.e)) {
      return false;
    }
  }
  return true;
}

std::vector<std::string> PerezFitResult::Warnings() const {
  std::vector<std::string> out;
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) {
    const PerezChannelFit& f = channels[c];
    const std::string ch = std::string("channel ") + names[c] + ": ";
    if (!f.converged) out.push_back(ch + "the fit did not converge");
    if (!f.covariance_ok)
      out.push_back(ch + "covariance rank deficient: the data do not determine every Perez parameter (ill-posed fit)");
    for (const std::string& name : f.parameters_at_bound) out.push_back(ch + name + " at its bound");
    if (f.positivity_penalty_points > 0)
      out.push_back(ch + "positivity penalty active at " + std::to_string(f.positivity_penalty_points) +
                    " of 181 indicatrix points");
    if (shared_shape) break;
  }
  if (horizon_guard_samples > 0)
    out.push_back(std::to_string(horizon_guard_samples) + " samples within the horizon guard (cos zenith < " +
                  std::to_string(kPerezMinCosZenith) + ")");
  return out;
}

std::string PerezFitResult::Report() const {
  std::string out = std::string("Perez fit (") + (shared_shape ? "shared shape" : "per channel") + ")\n";
  const char* names[3] = {"R", "G", "B"};
  char line[512];
  for (int c = 0; c < 3; ++c) {
    const PerezChannelFit& f = channels[c];
    const Eigen::Matrix<double, 6, 1> sd = f.StandardDeviations();
    std::snprintf(line, sizeof line,
                  "  %s: Lz %.6g +- %.2g, a %.5f +- %.2g, b %.5f +- %.2g, c %.5f +- %.2g, d %.5f +- %.2g, "
                  "e %.5f +- %.2g%s\n     n %d, cost %.4g, %d iterations, %s, start %s, RMS %.3g %%\n",
                  names[c], f.lz, sd[0], f.k.a, sd[1], f.k.b, sd[2], f.k.c, sd[3], f.k.d, sd[4], f.k.e, sd[5],
                  f.covariance_ok ? "" : " (covariance not available: rank deficient)", f.sample_count,
                  f.final_cost, f.iterations, f.converged ? "converged" : "NOT converged", f.start_name.c_str(),
                  100 * f.rms_relative);
    out += line;
  }
  return out;
}

}  // namespace skydome
