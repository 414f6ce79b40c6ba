#include "calibration/laser_calibration.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <sstream>

#include "core/util/angles.h"

namespace lintel::calibration {
namespace {

// v = cy + fy tan(atan(b / Z) - theta); parameters (fy, cy, theta).
struct RowResidual {
  RowResidual(double z_m, double row_px, double baseline) : z(z_m), row(row_px), b(baseline) {}
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = T(row) - (p[1] + p[0] * ceres::tan(ceres::atan(T(b / z)) - p[2]));
    return true;
  }
  double z, row, b;
};

class Progress : public ceres::IterationCallback {
 public:
  explicit Progress(const std::function<bool(int)>* f) : f_(f) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (*f_ && !(*f_)(s.iteration)) return ceres::SOLVER_ABORT;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<bool(int)>* f_;
};

struct Fit {
  bool ok = false, cancelled = false;
  double p[3] = {0, 0, 0};
  double cov[9] = {0};
  double final_cost = 0;
  int iterations = 0;
};

Fit Solve(const std::vector<Sample>& samples, const Options& o, bool with_covariance) {
  Fit f;
  f.p[0] = o.initial.fy;
  f.p[1] = o.initial.cy;
  f.p[2] = o.initial.theta;
  ceres::Problem problem;
  for (const Sample& s : samples) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RowResidual, 1, 3>(
                                 new RowResidual(s.distance_m, s.row, o.initial.baseline)),
                             new ceres::HuberLoss(1.0), f.p);
  }
  // Bounds: a 640x480 web camera between 30 and 110 degrees of view, the principal row in the
  // image, the laser within 10 degrees of the camera's axis.
  problem.SetParameterLowerBound(f.p, 0, 150);
  problem.SetParameterUpperBound(f.p, 0, 1200);
  problem.SetParameterLowerBound(f.p, 1, 0);
  problem.SetParameterUpperBound(f.p, 1, 480);
  problem.SetParameterLowerBound(f.p, 2, DegToRad(-10));
  problem.SetParameterUpperBound(f.p, 2, DegToRad(10));
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  Progress progress(&o.progress);
  if (o.progress) options.callbacks.push_back(&progress);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  f.iterations = int(summary.iterations.size());
  f.final_cost = summary.final_cost;
  f.cancelled = summary.termination_type == ceres::USER_FAILURE;
  f.ok = summary.IsSolutionUsable() && !f.cancelled;
  if (!f.ok || !with_covariance) return f;
  ceres::Covariance::Options copt;
  copt.algorithm_type = ceres::DENSE_SVD;
  copt.null_space_rank = -1;  // a near-degenerate direction gets a large variance, not a failure
  ceres::Covariance covariance(copt);
  std::vector<std::pair<const double*, const double*>> blocks = {{f.p, f.p}};
  if (!covariance.Compute(blocks, &problem) || !covariance.GetCovarianceBlock(f.p, f.p, f.cov)) {
    f.ok = false;
    return f;
  }
  // ceres gives (J^T J)^-1; scale by the residual variance estimated from the fit.
  const double dof = std::max(1.0, double(samples.size()) - 3.0);
  const double s2 = 2.0 * summary.final_cost / dof;
  for (double& c : f.cov) c *= s2;
  return f;
}

LaserModel ModelOf(const Options& o, const double* p) {
  LaserModel m = o.initial;
  m.fy = p[0];
  m.cy = p[1];
  m.theta = p[2];
  return m;
}

double DistanceOf(const LaserModel& m, double row) {
  const auto pt = m.Point(m.cx, row);
  return pt ? (*pt)[1] : std::nan("");
}

std::string Iso8601Now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

std::optional<std::string> SampleProblem(const Sample& s, const std::vector<Sample>& existing) {
  char buf[160];
  if (!std::isfinite(s.distance_m) || s.distance_m < 0.3 || s.distance_m > 10.0) {
    std::snprintf(buf, sizeof(buf), "distance %.3g m is outside 0.3 to 10 m (typed in cm or mm?)",
                  s.distance_m);
    return std::string(buf);
  }
  if (!std::isfinite(s.row) || s.columns <= 0)
    return std::string(
        "no laser stripe was found on the target (is the laser on, the target in view?)");
  if (s.row < 0 || s.row >= 480) return std::string("the stripe row is outside the image");
  for (const Sample& e : existing) {
    if (std::abs(e.distance_m - s.distance_m) < 0.005) {
      std::snprintf(buf, sizeof(buf), "a sample at %.3f m exists already; move the target first",
                    e.distance_m);
      return std::string(buf);
    }
  }
  return std::nullopt;
}

double MeasurementSigma(const LaserCalibration& c, double z, double row_sigma_px) {
  const double model = c.SigmaZ(z);
  const double row = std::abs(c.model.DepthPerRow(c.model.Row(z))) * row_sigma_px;
  return std::sqrt(model * model + row * row);
}

Report Calibrate(const std::vector<Sample>& samples, const Options& o) {
  Report r;
  r.calibration.samples = samples;
  r.calibration.model = o.initial;
  r.calibration.date = Iso8601Now();
  auto gate = [&](const std::string& name, bool ok, const std::string& detail) {
    r.gates.push_back({name, ok, detail});
  };
  char buf[256];
  const size_t n = samples.size();
  double lo = 1e9, hi = -1e9;
  for (const Sample& s : samples) lo = std::min(lo, s.distance_m), hi = std::max(hi, s.distance_m);
  std::snprintf(buf, sizeof(buf), "%zu distances (need %d)", n, o.min_samples);
  gate("samples", int(n) >= o.min_samples, buf);
  std::snprintf(buf, sizeof(buf), "span %.2f m (need %.2f m)", n ? hi - lo : 0.0, o.min_span_m);
  gate("span", n && hi - lo >= o.min_span_m, buf);
  if (n < 4) {  // three parameters need more than three samples for any uncertainty
    r.hint = "add samples: at least 4 to fit, 6 to accept, spread from about 0.8 m to 3.5 m";
    return r;
  }
  const Fit fit = Solve(samples, o, true);
  r.iterations = fit.iterations;
  r.cancelled = fit.cancelled;
  if (!fit.ok) {
    r.hint = fit.cancelled ? "cancelled"
                           : "the solver failed; check the samples for a mistyped distance";
    return r;
  }
  r.solved = true;
  LaserCalibration& c = r.calibration;
  c.model = ModelOf(o, fit.p);
  std::copy(std::begin(fit.cov), std::end(fit.cov), c.covariance.begin());
  double ss = 0;
  for (const Sample& s : samples) {
    const double res = s.row - c.model.Row(s.distance_m);
    r.residual_px.push_back(res);
    r.residual_mm.push_back((DistanceOf(c.model, s.row) - s.distance_m) * 1000);
    ss += res * res;
  }
  c.rms_px = std::sqrt(ss / double(n));
  // Leave one out: fit without the sample, then measure it.
  double loo = 0;
  for (size_t i = 0; i < n; ++i) {
    std::vector<Sample> rest = samples;
    rest.erase(rest.begin() + long(i));
    Options quiet = o;
    quiet.progress = nullptr;
    const Fit f = Solve(rest, quiet, false);
    const double e =
        f.ok ? (DistanceOf(ModelOf(o, f.p), samples[i].row) - samples[i].distance_m) * 1000
             : std::nan("");
    r.loo_error_mm.push_back(e);
    loo += e * e;
  }
  c.loo_rms_mm = std::sqrt(loo / double(n));
  const double sf = std::sqrt(c.covariance[0]), scy = std::sqrt(c.covariance[4]),
               sth = std::sqrt(c.covariance[8]);
  std::snprintf(buf, sizeof(buf), "RMS %.3f px (need < %.2f px)", c.rms_px, o.max_rms_px);
  gate("residuals", c.rms_px < o.max_rms_px, buf);
  std::snprintf(buf, sizeof(buf), "sigma fy %.2f%% (need < %.1f%%)", 100 * sf / c.model.fy,
                100 * o.max_rel_sigma_fy);
  gate("focal length", sf / c.model.fy < o.max_rel_sigma_fy, buf);
  std::snprintf(buf, sizeof(buf), "sigma cy %.2f px (need < %.1f px)", scy, o.max_sigma_cy_px);
  gate("principal row", scy < o.max_sigma_cy_px, buf);
  std::snprintf(buf, sizeof(buf), "sigma theta %.3f deg (need < %.2f deg)", RadToDeg(sth),
                o.max_sigma_theta_deg);
  gate("laser pitch", RadToDeg(sth) < o.max_sigma_theta_deg, buf);
  r.accepted = std::all_of(r.gates.begin(), r.gates.end(), [](const Gate& g) { return g.passed; });
  // Hint: the distance whose sample would shrink the worst range uncertainty over 1-3 m most.
  // Information adds: J^T J + j j^T / s^2, with j the row's gradient at that distance.
  const double s2 = std::max(1e-4, c.rms_px * c.rms_px);
  auto grad = [&](double z) {
    const double a = std::atan(c.model.baseline / z) - c.model.theta;
    const double sec2 = 1 / (std::cos(a) * std::cos(a));
    return std::array<double, 3>{std::tan(a), 1.0, -c.model.fy * sec2};
  };
  // Invert the current covariance to an information matrix (3x3).
  auto inv3 = [](const std::array<double, 9>& m, std::array<double, 9>* out) {
    const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                       m[2] * (m[3] * m[7] - m[4] * m[6]);
    if (std::abs(det) < 1e-300) return false;
    (*out)[0] = (m[4] * m[8] - m[5] * m[7]) / det;
    (*out)[1] = (m[2] * m[7] - m[1] * m[8]) / det;
    (*out)[2] = (m[1] * m[5] - m[2] * m[4]) / det;
    (*out)[3] = (m[5] * m[6] - m[3] * m[8]) / det;
    (*out)[4] = (m[0] * m[8] - m[2] * m[6]) / det;
    (*out)[5] = (m[2] * m[3] - m[0] * m[5]) / det;
    (*out)[6] = (m[3] * m[7] - m[4] * m[6]) / det;
    (*out)[7] = (m[1] * m[6] - m[0] * m[7]) / det;
    (*out)[8] = (m[0] * m[4] - m[1] * m[3]) / det;
    return true;
  };
  std::array<double, 9> info;
  if (inv3(c.covariance, &info)) {
    double best_z = 0, best = 1e9;
    for (double z = 0.6; z <= 4.01; z += 0.1) {
      // A distance already sampled (within 15 cm) is not a suggestion.
      bool taken = false;
      for (const Sample& s : samples) taken = taken || std::abs(s.distance_m - z) < 0.15;
      if (taken) continue;
      std::array<double, 9> m = info;
      const auto j = grad(z);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          m[size_t(a) * 3 + size_t(b)] += j[size_t(a)] * j[size_t(b)] / s2;
      LaserCalibration trial = c;
      if (!inv3(m, &trial.covariance)) continue;
      double worst = 0;
      for (double q = 1.0; q <= 3.0; q += 0.25) worst = std::max(worst, trial.SigmaZ(q));
      if (worst < best) best = worst, best_z = z;
    }
    double now = 0;
    for (double q = 1.0; q <= 3.0; q += 0.25) now = std::max(now, c.SigmaZ(q));
    // Less than a tenth better (or under 0.05 mm) is not worth another sample: say so.
    if (best_z == 0 || now - best < std::max(0.1 * now, 0.05e-3))
      std::snprintf(buf, sizeof(buf),
                    "the samples cover 1-3 m well: another adds little (worst range sigma over 1-3 "
                    "m %.2f mm)",
                    now * 1000);
    else
      std::snprintf(
          buf, sizeof(buf),
          "sample next at about %.1f m (the worst range sigma over 1-3 m would drop from %.2f to "
          "%.2f mm)",
          best_z, now * 1000, best * 1000);
    r.hint = buf;
  }
  return r;
}

std::string Report::Text() const {
  std::ostringstream o;
  char buf[256];
  const LaserCalibration& c = calibration;
  if (solved) {
    // One parameter a line: the report reads whole in the bench's narrow Calibration dock.
    std::snprintf(buf, sizeof(buf),
                  "fy       %8.2f +- %.2f px\ncy       %8.2f +- %.2f px\n"
                  "theta    %8.3f +- %.3f deg\nbaseline %8.3f m (fixed)\n",
                  c.model.fy, std::sqrt(c.covariance[0]), c.model.cy, std::sqrt(c.covariance[4]),
                  RadToDeg(c.model.theta), RadToDeg(std::sqrt(c.covariance[8])), c.model.baseline);
    o << buf;
    std::snprintf(buf, sizeof(buf), "RMS %.3f px, leave-one-out RMS %.1f mm, %d iterations\n",
                  c.rms_px, c.loo_rms_mm, iterations);
    o << buf;
    o << "  distance    row      residual       leave-one-out\n";
    for (size_t i = 0; i < c.samples.size(); ++i) {
      std::snprintf(buf, sizeof(buf), "  %6.3f m  %7.2f  %+7.3f px %+7.1f mm   %+7.1f mm\n",
                    c.samples[i].distance_m, c.samples[i].row, residual_px[i], residual_mm[i],
                    loo_error_mm[i]);
      o << buf;
    }
  }
  for (const Gate& g : gates)
    o << (g.passed ? "  pass  " : "  FAIL  ") << g.name << ": " << g.detail << "\n";
  o << (accepted    ? "accepted"
        : cancelled ? "cancelled"
                    : "not accepted")
    << (hint.empty() ? "" : "; " + hint) << "\n";
  return o.str();
}

}  // namespace lintel::calibration
