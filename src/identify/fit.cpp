#include "wheeltwin/identify/fit.hpp"

#include <ceres/dynamic_numeric_diff_cost_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <thread>

#include "wheeltwin/batch/executor.hpp"
#include "wheeltwin/run/run_scenario.hpp"

namespace wheeltwin::identify {

namespace {

// the two-sided quantile of the standard normal for a central interval of level c
double normal_quantile(double c) {
  // bisection on erf: z with erf(z / sqrt 2) = c
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::erf(mid / std::sqrt(2.0)) < c ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// what the fit works on: the parameters as multiples of their nominal values
struct Problem {
  const std::vector<FitLog>& logs;
  const std::vector<ParamDef>& defs;
  std::vector<Segment> segs;
  std::vector<double> unit;  // physical value = x * unit
  std::size_t stride = 4;
  std::array<double, kResidualChannels> scales{};
  double warmup_s = kDefaultWarmup_s;

  std::size_t residuals_of(std::size_t j) const {
    return compared_records(segs[j], stride) * kResidualChannels;
  }
  std::vector<double> physical(const double* x) const {
    std::vector<double> v(defs.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = x[i] * unit[i];
    return v;
  }
  // the scaled residuals of segment j at x; false when its rollout fails
  bool residuals(std::size_t j, const double* x, double* r, Rollout* keep = nullptr) const {
    Rollout ro;
    const std::vector<double> v = physical(x);
    if (!rollout(logs[segs[j].log], segs[j], defs, v.data(), stride, ro, nullptr, warmup_s))
      return false;
    for (std::size_t i = 0; i < ro.sim.size(); ++i) {
      for (int c = 0; c < kResidualChannels; ++c) {
        const double e = (ro.sim[i][c] - ro.logged[i][c]) / scales[c];
        r[i * kResidualChannels + c] = std::isfinite(e) ? e : 0.0;
      }
    }
    if (keep) *keep = std::move(ro);
    return true;
  }
};

struct SegmentCost {
  const Problem* p;
  std::size_t j;
  bool operator()(double const* const* x, double* r) const { return p->residuals(j, x[0], r); }
};

// the scaled Jacobian (central differences, step h of each multiple), all segments stacked
Eigen::MatrixXd jacobian(const Problem& p, const std::vector<double>& x, double h, int threads) {
  const std::size_t np = x.size(), ns = p.segs.size();
  std::vector<std::size_t> row0(ns + 1, 0);
  for (std::size_t j = 0; j < ns; ++j) row0[j + 1] = row0[j] + p.residuals_of(j);
  Eigen::MatrixXd J =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(row0[ns]), static_cast<Eigen::Index>(np));
  std::vector<std::vector<double>> plus(ns * np), minus(ns * np);
  batch::parallel_for(ns * np * 2, threads, [&](std::size_t task) {
    const std::size_t k = task / 2, j = k / np, i = k % np;
    std::vector<double> xi = x;
    const double step = task % 2 == 0 ? h : -h;
    xi[i] += step;
    std::vector<double>& out = task % 2 == 0 ? plus[k] : minus[k];
    out.assign(p.residuals_of(j), 0.0);
    if (!p.residuals(j, xi.data(), out.data())) out.assign(out.size(), NAN);
  });
  for (std::size_t j = 0; j < ns; ++j) {
    for (std::size_t i = 0; i < np; ++i) {
      const std::vector<double>& a = plus[j * np + i];
      const std::vector<double>& b = minus[j * np + i];
      for (std::size_t r = 0; r < a.size(); ++r) {
        const double d = (a[r] - b[r]) / (2.0 * h);
        J(static_cast<Eigen::Index>(row0[j] + r), static_cast<Eigen::Index>(i)) =
            std::isfinite(d) ? d : 0.0;
      }
    }
  }
  return J;
}

// every segment's rollout at x: scaled residuals stacked, the rollouts kept
bool evaluate_all(const Problem& p, const std::vector<double>& x, int threads,
                  std::vector<double>& r, std::vector<Rollout>& kept) {
  const std::size_t ns = p.segs.size();
  std::vector<std::vector<double>> parts(ns);
  std::vector<char> ok(ns, 0);
  kept.assign(ns, {});
  batch::parallel_for(ns, threads, [&](std::size_t j) {
    parts[j].assign(p.residuals_of(j), 0.0);
    ok[j] = p.residuals(j, x.data(), parts[j].data(), &kept[j]);
  });
  r.clear();
  for (std::size_t j = 0; j < ns; ++j) {
    if (!ok[j]) return false;
    r.insert(r.end(), parts[j].begin(), parts[j].end());
  }
  return true;
}

double pos_rms(const Rollout& ro) {
  double s = 0.0;
  long n = 0;
  for (std::size_t i = 0; i < ro.sim.size(); ++i) {
    const double d = std::hypot(ro.sim[i][0] - ro.logged[i][0], ro.sim[i][1] - ro.logged[i][1]);
    if (!std::isfinite(d)) continue;
    s += d * d;
    ++n;
  }
  return n ? std::sqrt(s / static_cast<double>(n)) : NAN;
}

// per channel RMS of the unscaled residuals over every rollout
std::array<double, kResidualChannels> channel_rms(const std::vector<Rollout>& all) {
  std::array<double, kResidualChannels> s{}, out{};
  std::array<long, kResidualChannels> n{};
  for (const Rollout& ro : all) {
    for (std::size_t i = 0; i < ro.sim.size(); ++i) {
      for (int c = 0; c < kResidualChannels; ++c) {
        const double e = ro.sim[i][c] - ro.logged[i][c];
        if (!std::isfinite(e)) continue;
        s[c] += e * e;
        ++n[c];
      }
    }
  }
  for (int c = 0; c < kResidualChannels; ++c)
    out[c] = n[c] ? std::sqrt(s[c] / static_cast<double>(n[c])) : NAN;
  return out;
}

// one Ceres pass from x, the parameters flagged constant held
ceres::Solver::Summary solve(const Problem& p, std::vector<double>& x,
                             const std::vector<int>& constant, const FitOptions& o) {
  ceres::Problem problem;
  const int np = static_cast<int>(x.size());
  ceres::NumericDiffOptions nd;
  nd.relative_step_size = 1e-3;
  for (std::size_t j = 0; j < p.segs.size(); ++j) {
    auto* cost = new ceres::DynamicNumericDiffCostFunction<SegmentCost, ceres::CENTRAL>(
        new SegmentCost{&p, j}, ceres::TAKE_OWNERSHIP, nd);
    cost->AddParameterBlock(np);
    cost->SetNumResiduals(static_cast<int>(p.residuals_of(j)));
    problem.AddResidualBlock(cost, nullptr, x.data());
  }
  for (int i = 0; i < np; ++i) {
    problem.SetParameterLowerBound(x.data(), i, p.defs[i].lower / p.unit[i]);
    problem.SetParameterUpperBound(x.data(), i, p.defs[i].upper / p.unit[i]);
  }
  if (!constant.empty()) {
    if (static_cast<int>(constant.size()) == np) {
      problem.SetParameterBlockConstant(x.data());
    } else {
      problem.SetManifold(x.data(), new ceres::SubsetManifold(np, constant));
    }
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.num_threads = o.threads;
  so.function_tolerance = 1e-7;
  so.parameter_tolerance = 1e-7;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  return summary;
}

// the parameters a weak singular direction of J loads on (J's columns are multiples of the
// nominal values, so directions compare across units)
std::vector<int> weak_parameters(const Eigen::MatrixXd& J, double tolerance,
                                 std::vector<double>* relative_sv, std::vector<double>* weakest) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  const Eigen::MatrixXd V = svd.matrixV();
  const double smax = s.size() ? s(0) : 0.0;
  std::vector<int> weak;
  if (weakest) weakest->assign(J.cols(), 1.0);
  if (relative_sv) relative_sv->clear();
  for (Eigen::Index k = 0; k < s.size(); ++k) {
    const double rel = smax > 0 ? s(k) / smax : 0.0;
    if (relative_sv) relative_sv->push_back(rel);
    if (rel >= tolerance) continue;
    for (Eigen::Index i = 0; i < J.cols(); ++i) {
      if (std::abs(V(i, k)) <= 0.3) continue;
      if (std::find(weak.begin(), weak.end(), static_cast<int>(i)) == weak.end())
        weak.push_back(static_cast<int>(i));
      if (weakest) (*weakest)[i] = std::min((*weakest)[i], rel);
    }
  }
  std::sort(weak.begin(), weak.end());
  return weak;
}

}  // namespace

FitResult fit(const std::vector<FitLog>& logs, const std::vector<ParamDef>& defs,
              const FitOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  FitResult out;
  Problem p{logs,
            defs,
            make_segments(logs, options.segment_s),
            {},
            options.stride,
            options.scales,
            options.warmup_s};
  if (p.segs.empty()) throw std::runtime_error("identify: the logs hold no segment to fit");
  const std::size_t np = defs.size();
  std::vector<double> x(np, 1.0);
  const scenario::Scenario& s0 = logs.front().run.scenario;
  for (std::size_t i = 0; i < np; ++i) {
    const double v = value_in(defs[i], s0, logs.front().nominal);
    p.unit.push_back(std::abs(v) > 1e-9 ? std::abs(v) : 1.0);
    x[i] = v / p.unit[i];
    ParamResult r;
    r.def = defs[i];
    r.nominal = v;
    out.params.push_back(r);
  }
  for (const FitLog& l : logs) {
    for (const ParamDef& d : defs) {
      if (d.name == "motor_constant" && !l.actuation.pwm)
        out.warnings.push_back(l.name +
                               ": a plain twin log holds wheel torque, not PWM: it says "
                               "nothing about motor_constant");
    }
  }

  // the starting point: every rollout must run
  std::vector<double> r;
  std::vector<Rollout> nominal;
  if (!evaluate_all(p, x, options.threads, r, nominal))
    throw std::runtime_error("identify: a segment's rollout fails at the nominal parameters");
  out.rms_nominal = channel_rms(nominal);

  // parameters the logs do not excite at all are held at their nominal values
  const double h = 1e-3;
  std::vector<double> sv, weakest;
  std::vector<int> held = weak_parameters(jacobian(p, x, h, options.threads), 1e-8, &sv, &weakest);

  // pass 1 with the given noise scales, pass 2 with each channel's RMS residual
  for (int pass = 0; pass < 2; ++pass) {
    const ceres::Solver::Summary sum = solve(p, x, held, options);
    if (pass == 0) out.cost_initial = sum.initial_cost;
    out.iterations += static_cast<int>(sum.iterations.size());
    out.termination = sum.BriefReport();
    out.converged = sum.termination_type == ceres::CONVERGENCE;
    out.cost_final = sum.final_cost;
    if (pass == 1) break;
    std::vector<Rollout> at;
    if (!evaluate_all(p, x, options.threads, r, at)) break;
    const std::array<double, kResidualChannels> rms = channel_rms(at);
    for (int c = 0; c < kResidualChannels; ++c)
      if (std::isfinite(rms[c]) && rms[c] > 1e-9) p.scales[c] = rms[c];
  }
  out.scales = p.scales;

  // at the solution: residuals, Jacobian, identifiability, covariance
  std::vector<Rollout> fitted;
  if (!evaluate_all(p, x, options.threads, r, fitted))
    throw std::runtime_error("identify: a segment's rollout fails at the solution");
  out.rms_fitted = channel_rms(fitted);
  out.residuals = r.size();
  const Eigen::MatrixXd J = jacobian(p, x, h, options.threads);
  std::vector<int> weak = weak_parameters(J, options.rank_tolerance, &sv, &weakest);
  for (int i : held)
    if (std::find(weak.begin(), weak.end(), i) == weak.end()) weak.push_back(i);
  out.singular_values = sv;
  std::vector<int> keep;
  for (int i = 0; i < static_cast<int>(np); ++i)
    if (std::find(weak.begin(), weak.end(), i) == weak.end()) keep.push_back(i);
  double ssr = 0.0;
  for (double e : r) ssr += e * e;
  const double dof =
      std::max(1.0, static_cast<double>(r.size()) - static_cast<double>(keep.size()));
  const double s2 = ssr / dof;
  out.residual_sigma = std::sqrt(s2);
  // lag-1 autocorrelation within each segment's channel series
  {
    double num = 0.0, den = 0.0;
    std::size_t row = 0;
    for (std::size_t j = 0; j < p.segs.size(); ++j) {
      const std::size_t n = compared_records(p.segs[j], p.stride);
      for (int c = 0; c < kResidualChannels; ++c) {
        for (std::size_t i = 0; i < n; ++i) {
          const double e = r[row + i * kResidualChannels + c];
          den += e * e;
          if (i > 0) num += e * r[row + (i - 1) * kResidualChannels + c];
        }
      }
      row += n * kResidualChannels;
    }
    out.autocorrelation = den > 0 ? std::clamp(num / den, 0.0, 0.99) : 0.0;
    out.variance_inflation = (1.0 + out.autocorrelation) / (1.0 - out.autocorrelation);
  }
  const double z = normal_quantile(options.confidence);
  Eigen::MatrixXd Jk(J.rows(), static_cast<Eigen::Index>(keep.size()));
  for (std::size_t a = 0; a < keep.size(); ++a)
    Jk.col(static_cast<Eigen::Index>(a)) = J.col(keep[a]);
  const Eigen::MatrixXd cov =
      keep.empty() ? Eigen::MatrixXd()
                   : Eigen::MatrixXd((Jk.transpose() * Jk)
                                         .ldlt()
                                         .solve(Eigen::MatrixXd::Identity(Jk.cols(), Jk.cols())) *
                                     (s2 * out.variance_inflation));
  out.correlation = cov;
  for (Eigen::Index a = 0; a < cov.rows(); ++a)
    for (Eigen::Index b = 0; b < cov.cols(); ++b)
      out.correlation(a, b) = cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
  for (std::size_t i = 0; i < np; ++i) {
    ParamResult& pr = out.params[i];
    pr.value = x[i] * p.unit[i];
    const auto it = std::find(keep.begin(), keep.end(), static_cast<int>(i));
    if (it == keep.end()) {
      pr.identifiable = false;
      char why[300];
      std::snprintf(why, sizeof why,
                    "the Jacobian is rank-deficient along it (singular value %.3g of the "
                    "largest, below %.3g): the logs need %s",
                    weakest[i], options.rank_tolerance, pr.def.excites.c_str());
      pr.why = why;
      pr.sd = pr.lower = pr.upper = NAN;
      continue;
    }
    const auto a = static_cast<Eigen::Index>(it - keep.begin());
    pr.sd = std::sqrt(cov(a, a)) * p.unit[i];
    pr.lower = pr.value - z * pr.sd;
    pr.upper = pr.value + z * pr.sd;
  }
  for (std::size_t j = 0; j < p.segs.size(); ++j) {
    SegmentTrace t;
    t.seg = p.segs[j];
    t.pos_rms_nominal_m = pos_rms(nominal[j]);
    t.pos_rms_fitted_m = pos_rms(fitted[j]);
    t.nominal = std::move(nominal[j]);
    t.fitted = std::move(fitted[j]);
    out.segments.push_back(std::move(t));
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

std::vector<HoldoutSegment> holdout(const std::vector<FitLog>& logs,
                                    const std::vector<ParamDef>& defs, const FitResult& fitted,
                                    double segment_s, int threads, double warmup_s) {
  const std::vector<Segment> segs = make_segments(logs, segment_s);
  std::vector<HoldoutSegment> out(segs.size());
  std::vector<double> nominal, value;
  for (const ParamResult& p : fitted.params) {
    nominal.push_back(p.nominal);
    value.push_back(p.identifiable ? p.value : p.nominal);
  }
  batch::parallel_for(segs.size() * 2, threads, [&](std::size_t task) {
    const Segment& s = segs[task / 2];
    HoldoutSegment& h = out[task / 2];
    const FitLog& l = logs[s.log];
    Rollout ro;
    const bool calibrated = task % 2 == 1;
    const int t = l.data.channel("t_s");
    if (!calibrated) {
      h.log = l.name;
      h.t0_s = l.data.at(s.k0, t);
      h.t1_s = l.data.at(s.k1 - 1, t);
    }
    if (rollout(l, s, defs, calibrated ? value.data() : nominal.data(), 1, ro, nullptr, warmup_s))
      (calibrated ? h.pos_rms_fitted_m : h.pos_rms_nominal_m) = pos_rms(ro);
  });
  return out;
}

Derived yaw_inertia(const FitLog& log, const FitResult& f, double confidence) {
  Derived d;
  d.name = "yaw_inertia";
  d.unit = "kg m^2";
  double m = log.nominal.occupant_kg, s = 1.0, sd_s = 0.0;
  for (const ParamResult& p : f.params) {
    if (!p.identifiable) continue;
    if (p.def.name == "occupant_mass") m = p.value;
    if (p.def.name == "inertia_scale") s = p.value, sd_s = p.sd;
  }
  auto inertia = [&](double mass, double scale) {
    scenario::Scenario sc = log.run.scenario;
    sc.plant = {};
    sc.plant.occupant_kg = mass;
    sc.plant.inertia_scale = scale;
    return run::load_plant(sc).platform.I_kgm2;
  };
  d.nominal = inertia(log.nominal.occupant_kg, 1.0);
  d.value = inertia(m, s);
  const double slope = (inertia(m, s + 0.1) - d.value) / 0.1;
  d.sd = std::abs(slope) * sd_s;
  const double z = normal_quantile(confidence);
  d.lower = d.value - z * d.sd;
  d.upper = d.value + z * d.sd;
  return d;
}

}  // namespace wheeltwin::identify
