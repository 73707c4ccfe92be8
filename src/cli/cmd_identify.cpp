// `wheeltwin identify LOG...`: calibration of the twin from flight logs, least squares over
// open-loop rollouts of log segments (docs/identification.md).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "wheeltwin/identify/fit.hpp"
#include "wheeltwin/identify/identify_report.hpp"

namespace wheeltwin::cli {

Action add_identify(CLI::App& app) {
  struct Options {
    std::vector<std::string> logs, holdout;
    std::string params, out, against = "auto", tyre, scenario;
    identify::FitOptions fit;
    double holdout_segment_s = 30.0;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "identify",
      "Calibrate the twin from flight logs: least squares over open-loop rollouts of log "
      "segments, each from its logged state (multiple shooting)");
  cmd->add_option("LOG", o->logs, "Flight logs to fit (one file each)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--params", o->params,
                  "Comma-separated parameters: occupant_mass, inertia_scale, mu_s, mu_c, sigma0, "
                  "v_s, motor_constant, wheel_damping")
      ->required();
  cmd->add_option("--out", o->out, "Output folder (created)")->required();
  cmd->add_option("--segment", o->fit.segment_s, "Length of the shooting segments [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  cmd->add_option("--warmup", o->fit.warmup_s,
                  "Warm-up of a segment that starts in motion, along the logged motion before "
                  "it [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--stride", o->fit.stride, "Compare every N-th record")
      ->capture_default_str()
      ->check(CLI::Range(1, 200));
  cmd->add_option("--threads", o->fit.threads, "Rollouts in parallel (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--max-iterations", o->fit.max_iterations, "Ceres iterations per pass")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--confidence", o->fit.confidence, "Level of the intervals")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 0.999));
  cmd->add_option("--against", o->against,
                  "Pose and speeds compared with: auto (the twin's truth where the log has it, "
                  "else the chair's estimate), true, est")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "true", "est"}));
  cmd->add_option("--scenario", o->scenario,
                  "Scenario for logs that carry none (the chair's runtime): road, model, tyre")
      ->check(CLI::ExistingFile);
  cmd->add_option("--tyre", o->tyre,
                  "Tyre to start from (a models/tyres name or a file; default: the log's)");
  cmd->add_option("--holdout", o->holdout, "Held-out logs: before/after error, not fitted")
      ->check(CLI::ExistingFile);
  cmd->add_option("--holdout-segment", o->holdout_segment_s,
                  "Length of the held-out comparison's segments [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  return [o] {
    std::vector<identify::ParamDef> defs;
    std::vector<identify::FitLog> logs, held;
    try {
      defs = identify::parse_param_list(o->params);
      for (const std::string& l : o->logs)
        logs.push_back(identify::prepare_log({l}, o->against, o->tyre, o->scenario));
      for (const std::string& l : o->holdout)
        held.push_back(identify::prepare_log({l}, o->against, o->tyre, o->scenario));
    } catch (const std::exception& e) {
      std::cerr << "identify: " << e.what() << '\n';
      return kExitInvalidInput;
    }
    for (const auto* set : {&logs, &held})
      for (const identify::FitLog& l : *set)
        for (const std::string& w : l.warnings)
          std::fprintf(stderr, "identify: warning: %s\n", w.c_str());
    identify::FitResult f;
    identify::ReportContext c;
    try {
      f = identify::fit(logs, defs, o->fit);
      c.logs = o->logs;
      c.holdout_logs = o->holdout;
      c.options = o->fit;
      c.holdout_segment_s = o->holdout_segment_s;
      if (!held.empty())
        c.holdout =
            identify::holdout(held, defs, f, o->holdout_segment_s, o->fit.threads, o->fit.warmup_s);
      for (const identify::ParamDef& d : defs) {
        if (d.name == "inertia_scale" || d.name == "occupant_mass") {
          c.derived.push_back(identify::yaw_inertia(logs.front(), f, o->fit.confidence));
          break;
        }
      }
      c.tyre = &logs.front().run.scenario.road.tyre;
      identify::write_identify_outputs(o->out, f, logs, c);
    } catch (const std::exception& e) {
      std::cerr << "identify: " << e.what() << '\n';
      return kExitRunFailed;
    }
    for (const std::string& w : f.warnings)
      std::fprintf(stderr, "identify: warning: %s\n", w.c_str());
    std::printf(
        "identify: %zu logs, %zu segments of %g s, %zu residuals, %d iterations, %.1f s: %s\n",
        logs.size(), f.segments.size(), o->fit.segment_s, f.residuals, f.iterations, f.wall_s,
        f.converged ? "converged" : "not converged");
    for (const identify::ParamResult& p : f.params) {
      if (p.identifiable) {
        std::printf("  %-15s %12.6g %-9s (nominal %.6g; %.0f %% interval [%.6g, %.6g])\n",
                    p.def.name.c_str(), p.value, p.def.unit.c_str(), p.nominal,
                    100 * o->fit.confidence, p.lower, p.upper);
      } else {
        std::printf("  %-15s %12s %-9s (nominal %.6g)\n", p.def.name.c_str(), "-",
                    p.def.unit.c_str(), p.nominal);
        std::fprintf(stderr, "identify: warning: %s is not identifiable from these logs: %s\n",
                     p.def.name.c_str(), p.why.c_str());
      }
    }
    for (const identify::Derived& d : c.derived)
      std::printf("  %-15s %12.6g %-9s (derived; nominal %.6g; interval [%.6g, %.6g])\n",
                  d.name.c_str(), d.value, d.unit.c_str(), d.nominal, d.lower, d.upper);
    if (!c.holdout.empty()) {
      double n = 0, fi = 0;
      int k = 0;
      for (const auto& h : c.holdout)
        if (std::isfinite(h.pos_rms_nominal_m) && std::isfinite(h.pos_rms_fitted_m))
          n += h.pos_rms_nominal_m * h.pos_rms_nominal_m,
              fi += h.pos_rms_fitted_m * h.pos_rms_fitted_m, ++k;
      if (k)
        std::printf(
            "  held out: position RMS over %g s segments %.4g m nominal, %.4g m calibrated\n",
            o->holdout_segment_s, std::sqrt(n / k), std::sqrt(fi / k));
    }
    std::printf("  outputs in %s (params.json, overlay.yaml, report.html, report.json)\n",
                o->out.c_str());
    return kExitOk;
  };
}

}  // namespace wheeltwin::cli
