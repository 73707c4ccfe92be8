// The envelope Monte Carlo's report (docs/batch-and-tuning.md): batch results classified per
// stratum (tipped, diverged, slip above 0.3 m/s too long, reference inside or outside the
// friction and stability limits with its position or cross-track error, reported delay), one
// or several batches (e.g. the traction stage off and on) side by side.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wheeltwin/batch/results.hpp"

namespace wheeltwin::batch {

/// The acceptance bounds of the envelope (issue 16).
struct EnvelopeBounds {
  double slip_over_s = 0.5;                ///< Allowed total time with |slip| > 0.3 m/s [s].
  double feasible_position_m = 0.10;       ///< Feasible references: max |C - C_r| from 3 s [m].
  double infeasible_cross_track_m = 0.15;  ///< Others: max cross-track error [m].
};

/// Counts of one stratum in one batch.
struct StratumCounts {
  std::string label;    ///< The batch's label.
  std::string stratum;  ///< Scenario name and the values of the grouping keys.
  int runs = 0;
  int ok = 0;
  int tipped = 0;
  int diverged = 0;              ///< diverged or error.
  int other_failed = 0;          ///< limited, collided, interrupted.
  int slip_over = 0;             ///< slip_over_0p3_s above the bound.
  int feasible = 0;              ///< reference_feasible.
  int feasible_position_ok = 0;  ///< ... and within feasible_position_m.
  int infeasible = 0;
  int infeasible_cross_track_ok = 0;         ///< ... and within infeasible_cross_track_m.
  int delay_reported = 0;                    ///< Runs whose summary has reference_delay_s.
  double delay_mean_s = 0, delay_max_s = 0;  ///< Over those (NaN: none).
  double position_error_mean_m = 0;          ///< Mean max_position_error_from_3s_m of ok runs.
  double cross_track_mean_m = 0;             ///< Mean cross_track_max_m of ok runs.
  /// Every run met the bounds: not tipped or diverged, slip within, its error bound met.
  bool met() const {
    return tipped == 0 && diverged == 0 && slip_over == 0 && feasible_position_ok == feasible &&
           infeasible_cross_track_ok == infeasible && other_failed == 0;
  }
};

/// The stratum of a row: its scenario name, then "key=value" of each of by found among its
/// sweep and sample values.
std::string stratum_of(const ResultRow& row, const std::vector<std::string>& by);

/// Classifies rows (one batch, label) per stratum, strata in order of first appearance, and
/// a final "all" stratum over every row.
std::vector<StratumCounts> classify_envelope(const std::vector<ResultRow>& rows,
                                             const std::string& label,
                                             const std::vector<std::string>& by,
                                             const EnvelopeBounds& bounds = {});

/// Writes envelope.csv (a row per stratum and batch), envelope.md (a table per batch, then
/// the batches side by side where there are several) and envelope.json into dir.
void write_envelope_report(const std::vector<StratumCounts>& counts, const EnvelopeBounds& bounds,
                           const std::filesystem::path& dir);

}  // namespace wheeltwin::batch
