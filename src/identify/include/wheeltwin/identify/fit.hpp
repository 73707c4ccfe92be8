// The least-squares fit of `wheeltwin identify`: Ceres over the open-loop rollouts of every
// segment of every log (multiple shooting), the covariance at the solution from the
// Jacobian scaled by the residual variance, and the identifiability of each parameter from
// the Jacobian's singular values.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "wheeltwin/identify/log_segments.hpp"

namespace wheeltwin::identify {

/// How to fit.
struct FitOptions {
  double segment_s = 5.0;  ///< Length of the shooting segments [s].
  std::size_t stride = 4;  ///< Every stride-th record of a segment is compared.
  /// Warm-up of a segment that starts in motion (see rollout()) [s].
  double warmup_s = kDefaultWarmup_s;
  int threads = 2;           ///< Rollouts run in parallel (results do not depend on it).
  int max_iterations = 25;   ///< Ceres iterations per pass.
  double confidence = 0.90;  ///< Level of the intervals.
  /// Noise scale of each residual channel (x, y, heading, v, w, two wheel speeds, two
  /// currents) for the first pass; the second pass uses each channel's RMS residual.
  std::array<double, kResidualChannels> scales{0.01, 0.01, 0.01, 0.01, 0.01, 0.05, 0.05, 0.5, 0.5};
  /// A parameter is unidentifiable when a singular direction of the scaled Jacobian weaker
  /// than this fraction of the strongest loads on it (|v| > 0.3).
  double rank_tolerance = 1e-3;
};

/// One parameter's result.
struct ParamResult {
  ParamDef def;
  double nominal = 0.0;             ///< Where the fit started (the twin's value).
  double value = 0.0;               ///< At the solution (meaningless when !identifiable).
  double sd = 0.0;                  ///< Standard deviation [def.unit].
  double lower = 0.0, upper = 0.0;  ///< The confidence interval.
  bool identifiable = true;
  std::string why;  ///< When not identifiable: the singular value and what it needs.
};

/// The fit's trace of one segment at the nominal and the fitted parameters.
struct SegmentTrace {
  Segment seg;
  Rollout nominal, fitted;
  double pos_rms_nominal_m = 0.0, pos_rms_fitted_m = 0.0;
};

/// The whole result.
struct FitResult {
  std::vector<ParamResult> params;
  Eigen::MatrixXd correlation;          ///< Between the identifiable parameters, in order.
  std::vector<double> singular_values;  ///< Of the scaled Jacobian, relative to the largest.
  double cost_initial = 0.0, cost_final = 0.0;
  int iterations = 0;
  bool converged = false;
  std::string termination;                         ///< Ceres's message of the last pass.
  std::array<double, kResidualChannels> scales{};  ///< The noise scales of the last pass.
  std::array<double, kResidualChannels> rms_nominal{}, rms_fitted{};  ///< Per channel.
  double residual_sigma = 0.0;      ///< RMS of the scaled residuals at the solution.
  double autocorrelation = 0.0;     ///< Lag-1 autocorrelation of the residuals.
  double variance_inflation = 1.0;  ///< (1 + rho) / (1 - rho) applied to the covariance.
  std::size_t residuals = 0;
  std::vector<SegmentTrace> segments;
  std::vector<std::string> warnings;
  double wall_s = 0.0;
};

/// Fits defs to logs. Throws std::runtime_error when no rollout of the starting point runs.
FitResult fit(const std::vector<FitLog>& logs, const std::vector<ParamDef>& defs,
              const FitOptions& options);

/// Held-out comparison: the RMS position error of each segment of segment_s of logs, replayed
/// from its logged state with the nominal and with the fitted parameters.
struct HoldoutSegment {
  std::string log;
  double t0_s = 0.0, t1_s = 0.0;
  double pos_rms_nominal_m = NAN, pos_rms_fitted_m = NAN;
};
std::vector<HoldoutSegment> holdout(const std::vector<FitLog>& logs,
                                    const std::vector<ParamDef>& defs, const FitResult& fitted,
                                    double segment_s, int threads,
                                    double warmup_s = kDefaultWarmup_s);

/// A value derived from the fitted ones.
struct Derived {
  std::string name, unit;
  double nominal = NAN, value = NAN, sd = NAN, lower = NAN, upper = NAN;
};

/// The platform's yaw inertia I (the dissertation's, about the vertical through P) of log's
/// model at the fitted occupant mass and inertia scale (nominal where not fitted); its
/// interval from the inertia scale's (I is linear in the scale), at the fit's confidence.
Derived yaw_inertia(const FitLog& log, const FitResult& fit, double confidence);

}  // namespace wheeltwin::identify
