// Cross-architecture replay: records a closed-loop input trace on the reduced slip plant,
// plays it open-loop through every law of the library, and compares two players' torques.
//   replay_trace record TRACE          (deterministic; run on one machine)
//   replay_trace play TRACE OUT        (run on each architecture)
//   replay_trace compare OUT_A OUT_B TOL_NM
// compare prints the largest absolute torque difference and passes when every row and status
// matches and every torque differs by at most TOL_NM [N m].
// Numbers are written as C99 hexadecimal floats, so files carry every bit.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/control/models/plant_simulator.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"

namespace wc = wheeltwin::control;

namespace {

constexpr int kFields = 38;

// one period's inputs, flattened in a fixed order
struct Sample {
  wc::Measurements m;
  wc::Oracle o;
  wc::Reference r;
};

template <typename V>
void put(std::vector<double>& out, const V& v) {
  for (int i = 0; i < v.size(); ++i) out.push_back(v[i]);
}

std::vector<double> flatten(const Sample& s) {
  std::vector<double> f{s.m.t_s};
  put(f, s.m.wheel_angle_rad);
  put(f, s.m.wheel_speed_radps);
  put(f, s.m.accel_body_mps2);
  put(f, s.m.gyro_body_radps);
  put(f, s.m.rpy_rad);
  put(f, s.m.range_m);
  put(f, s.o.pose_P);
  put(f, s.o.eta);
  put(f, s.o.bristle_m);
  put(f, s.o.normal_load_N);
  put(f, s.o.theta);
  put(f, s.r.pose);
  put(f, s.r.eta);
  put(f, s.r.eta_dot);
  put(f, s.r.eta_ddot);
  return f;
}

template <typename V>
void get(const double*& p, V& v) {
  for (int i = 0; i < v.size(); ++i) v[i] = *p++;
}

Sample unflatten(const std::vector<double>& f) {
  Sample s;
  const double* p = f.data();
  s.m.t_s = *p++;
  get(p, s.m.wheel_angle_rad);
  get(p, s.m.wheel_speed_radps);
  get(p, s.m.accel_body_mps2);
  get(p, s.m.gyro_body_radps);
  get(p, s.m.rpy_rad);
  get(p, s.m.range_m);
  get(p, s.o.pose_P);
  get(p, s.o.eta);
  get(p, s.o.bristle_m);
  get(p, s.o.normal_load_N);
  get(p, s.o.theta);
  get(p, s.r.pose);
  get(p, s.r.eta);
  get(p, s.r.eta_dot);
  get(p, s.r.eta_ddot);
  return s;
}

wc::LoopConfig loop_config(wc::StateSource source) {
  wc::LoopConfig c;
  c.platform = wc::models::example_platform();
  c.state_source = source;
  return c;
}

// record: Kanayama on the slip plant (theta = 2) following a 1.5 m circle from 0.3 m off
int record(const char* path) {
  FILE* f = std::fopen(path, "w");
  if (!f) return 2;
  wc::ControlLoop loop;
  if (loop.configure(loop_config(wc::StateSource::kOracle), "kanayama", wc::GainSet{}) !=
      wc::Status::kOk) {
    return 2;
  }
  wc::models::PlantOptions opt;
  opt.kind = wc::models::PlantKind::kSlip;
  opt.theta = Eigen::Vector2d::Constant(2.0);
  wc::models::PlantSimulator plant(wc::models::example_platform(), opt);
  const Eigen::Vector3d start(0.0, -0.3, 0.1);
  plant.reset(start);
  loop.reset(start, 0.0);
  const wc::ConstantSpeedTrajectory circle(Eigen::Vector3d::Zero(), 0.6, 0.4);
  wc::models::run_closed_loop(loop, circle, plant, 5.0,
                              [f](double t, const wc::Reference& r, const wc::Command&,
                                  const wc::models::PlantSimulator& pl) {
                                Sample s{pl.measurements(), pl.oracle(), r};
                                s.m.t_s = t;
                                for (double x : flatten(s)) std::fprintf(f, "%a ", x);
                                std::fputc('\n', f);
                              });
  std::fclose(f);
  return 0;
}

std::vector<Sample> load(const char* path) {
  std::vector<Sample> out;
  FILE* f = std::fopen(path, "r");
  if (!f) return out;
  std::vector<double> row(kFields);
  while (true) {
    int n = 0;
    for (; n < kFields; ++n) {
      if (std::fscanf(f, "%la", &row[n]) != 1) break;
    }
    if (n != kFields) break;
    out.push_back(unflatten(row));
  }
  std::fclose(f);
  return out;
}

// play: every law, both state sources (slip laws only with the oracle), open loop over the trace
int play(const char* trace, const char* path) {
  const std::vector<Sample> samples = load(trace);
  if (samples.empty()) return 2;
  FILE* f = std::fopen(path, "w");
  if (!f) return 2;
  for (const char* name : wc::law_names()) {
    for (const wc::StateSource src : {wc::StateSource::kOracle, wc::StateSource::kEstimated}) {
      wc::ControlLoop loop;
      if (loop.configure(loop_config(src), name, wc::GainSet{}) != wc::Status::kOk) return 2;
      if (src == wc::StateSource::kEstimated && loop.law()->needs_friction_state()) continue;
      loop.reset(samples.front().o.pose_P, samples.front().m.t_s - 0.005);
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const Sample& s = samples[k];
        const wc::Command c = loop.step(s.m, &s.o, s.r);
        std::fprintf(f, "%s %d %zu %a %a %d\n", name, static_cast<int>(src), k, c.torque_Nm.x(),
                     c.torque_Nm.y(), static_cast<int>(c.status));
      }
    }
  }
  std::fclose(f);
  return 0;
}

// compare: same rows, same statuses, torques within tol_Nm [N m]
int compare(const char* a_path, const char* b_path, double tol_Nm) {
  FILE* a = std::fopen(a_path, "r");
  FILE* b = std::fopen(b_path, "r");
  if (!a || !b) return 2;
  char na[64], nb[64];
  int sa, sb, ca, cb;
  std::size_t ka, kb;
  double ta[2], tb[2];
  double max_diff_Nm = 0.0;
  long rows = 0, bad = 0, differing = 0;
  while (true) {
    const int ra = std::fscanf(a, "%63s %d %zu %la %la %d", na, &sa, &ka, &ta[0], &ta[1], &ca);
    const int rb = std::fscanf(b, "%63s %d %zu %la %la %d", nb, &sb, &kb, &tb[0], &tb[1], &cb);
    if (ra != rb) {
      std::fprintf(stderr, "compare: files differ in length after %ld rows\n", rows);
      return 1;
    }
    if (ra != 6) break;
    ++rows;
    if (std::strcmp(na, nb) != 0 || sa != sb || ka != kb || ca != cb) {
      std::fprintf(stderr, "compare: row %ld differs: %s/%d/%zu status %d vs %s/%d/%zu status %d\n",
                   rows, na, sa, ka, ca, nb, sb, kb, cb);
      return 1;
    }
    for (int i = 0; i < 2; ++i) {
      const double d = std::abs(ta[i] - tb[i]);
      max_diff_Nm = std::max(max_diff_Nm, d);
      if (d != 0.0) ++differing;
      if (!(d <= tol_Nm)) {
        if (bad++ < 5)
          std::fprintf(stderr, "compare: %s src %d step %zu: %a vs %a\n", na, sa, ka, ta[i], tb[i]);
      }
    }
  }
  std::fclose(a);
  std::fclose(b);
  std::printf(
      "compare: %ld rows, max |torque difference| %.3e N m, %ld of %ld torques not "
      "bit-identical, %ld beyond %.1e N m\n",
      rows, max_diff_Nm, differing, 2 * rows, bad, tol_Nm);
  return rows > 0 && bad == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "record") return record(argv[2]);
  if (argc == 4 && std::string(argv[1]) == "play") return play(argv[2], argv[3]);
  if (argc == 5 && std::string(argv[1]) == "compare") {
    return compare(argv[2], argv[3], std::atof(argv[4]));
  }
  std::fprintf(stderr, "usage: %s record TRACE | play TRACE OUT | compare A B TOL_NM\n", argv[0]);
  return 2;
}
