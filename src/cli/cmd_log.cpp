// `wheeltwin log info|export`: what a flight log holds (docs/log-format.md), and its records
// as CSV with the header's metadata and configuration beside it, and figures.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "wheeltwin/render/figures.hpp"
#include "wheeltwin/runtime/log_summary.hpp"

namespace wheeltwin::cli {
namespace {

namespace fs = std::filesystem;
namespace fl = wheeltwin::runtime::flightlog;

// the files read in order as one log (rotated segments follow one another)
fl::LogData read_logs(const std::vector<std::string>& files) {
  fl::LogData d = fl::read_log(files.front());
  for (std::size_t i = 1; i < files.size(); ++i) {
    fl::append_segment(&d, fl::read_log(files[i]), files[i]);
  }
  return d;
}

// a log with something lost or damaged: the exit status says so
bool degraded(const fl::LogSummary& s) {
  return s.lost > 0 || s.crc_errors > 0 || s.trailing_bytes > 0 || !s.clean_end;
}

void print_info(const std::string& name, const fl::LogData& d, const fl::LogSummary& s) {
  std::printf("%s: flight log format %u, %llu bytes\n", name.c_str(), d.version,
              static_cast<unsigned long long>(d.file_bytes));
  std::printf("  source %s, build %s, created %s, law %s at %s Hz%s%s\n",
              d.meta_value("source", "?").c_str(), d.meta_value("build_id", "?").c_str(),
              d.meta_value("created_utc", "?").c_str(), d.meta_value("law", "?").c_str(),
              d.meta_value("rate_hz", "?").c_str(),
              d.meta_value("backend").empty() ? "" : ", backend ", d.meta_value("backend").c_str());
  std::printf("  config %s (%zu bytes, blake2b256 %s)\n  gains blake2b256 %s: %s\n",
              d.meta_value("config_name", "?").c_str(), d.meta_value("config").size(),
              d.meta_value("config_blake2b256", "?").c_str(),
              d.meta_value("gains_blake2b256", "?").c_str(),
              [&] {
                std::string g = d.meta_value("gains");
                for (char& c : g) c = c == '\n' ? ' ' : c;
                return g;
              }()
                  .c_str());
  std::printf("  metadata:");
  for (const fl::LogMeta& m : d.meta) std::printf(" %s", m.key.c_str());
  std::printf("\n  channels %zu:", d.channels.size());
  for (std::size_t c = 0; c < d.channels.size(); ++c) {
    std::printf("%s %s [%s] %s", c % 4 == 0 ? "\n   " : ",", d.channels[c].name.c_str(),
                d.channels[c].unit.c_str(), fl::type_name(d.channels[c].type));
  }
  std::printf("\n  records %llu (seq %llu..%llu), t %.3f..%.3f s, duration %.3f s\n",
              static_cast<unsigned long long>(s.records),
              static_cast<unsigned long long>(s.first_seq),
              static_cast<unsigned long long>(s.last_seq), s.t_first_s, s.t_last_s,
              s.t_last_s - s.t_first_s);
  std::printf(
      "  records lost %llu (writer's count %llu, sequence gaps %llu), CRC errors %llu, cut last "
      "record %llu bytes, closed cleanly %s\n",
      static_cast<unsigned long long>(s.lost), static_cast<unsigned long long>(d.lost_reported),
      static_cast<unsigned long long>(d.seq_gaps), static_cast<unsigned long long>(s.crc_errors),
      static_cast<unsigned long long>(s.trailing_bytes), s.clean_end ? "yes" : "no");
  for (const std::string& p : d.problems) std::printf("  damaged: %s\n", p.c_str());
  if (!std::isnan(s.step_max_us)) {
    std::printf(
        "  period timing: step p50 %.1f us, p99 %.1f us, max %.1f us; wake-up lateness p99 %.1f "
        "us, max %.1f us; deadline misses %llu\n",
        s.step_p50_us, s.step_p99_us, s.step_max_us, s.wake_p99_us, s.wake_max_us,
        static_cast<unsigned long long>(s.deadline_misses));
  }
  std::printf("  supervisor events %zu%s\n", s.events.size(), s.events.empty() ? "" : ":");
  const std::size_t shown = std::min<std::size_t>(s.events.size(), 20);
  for (std::size_t i = 0; i < shown; ++i) {
    const fl::LogEvent& e = s.events[i];
    std::printf("    t %.3f s:%s%s%s%s\n", e.t_s, e.raised ? " raised " : "",
                e.raised ? fl::fault_names(e.raised).c_str() : "", e.cleared ? " cleared " : "",
                e.cleared ? fl::fault_names(e.cleared).c_str() : "");
  }
  if (shown < s.events.size()) std::printf("    ... %zu more\n", s.events.size() - shown);
}

// log.json: the header's metadata (the config text goes to config.yaml), channels, figures
nlohmann::json info_json(const std::vector<std::string>& files, const fl::LogData& d,
                         const fl::LogSummary& s) {
  nlohmann::json j;
  j["files"] = files;
  j["format_version"] = d.version;
  for (const fl::LogMeta& m : d.meta) {
    if (m.key != "config") j["meta"][m.key] = m.value;
  }
  for (const fl::ChannelSpec& c : d.channels) {
    j["channels"].push_back({{"name", c.name}, {"unit", c.unit}, {"type", fl::type_name(c.type)}});
  }
  const auto num = [](double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); };
  j["records"] = s.records;
  j["first_seq"] = s.first_seq;
  j["last_seq"] = s.last_seq;
  j["t_first_s"] = num(s.t_first_s);
  j["t_last_s"] = num(s.t_last_s);
  j["records_lost"] = s.lost;
  j["writer_lost_count"] = d.lost_reported;
  j["sequence_gaps"] = d.seq_gaps;
  j["crc_errors"] = s.crc_errors;
  j["cut_last_record_bytes"] = s.trailing_bytes;
  j["closed_cleanly"] = s.clean_end;
  j["problems"] = d.problems;
  j["timing"] = {{"step_p50_us", num(s.step_p50_us)},      {"step_p99_us", num(s.step_p99_us)},
                 {"step_max_us", num(s.step_max_us)},      {"wake_late_p99_us", num(s.wake_p99_us)},
                 {"wake_late_max_us", num(s.wake_max_us)}, {"deadline_misses", s.deadline_misses}};
  j["events"] = nlohmann::json::array();
  for (const fl::LogEvent& e : s.events) {
    j["events"].push_back({{"t_s", num(e.t_s)},
                           {"raised", fl::fault_names(e.raised)},
                           {"cleared", fl::fault_names(e.cleared)}});
  }
  return j;
}

int export_log(const std::vector<std::string>& files, const std::string& dir, bool figures) {
  const fl::LogData d = read_logs(files);
  const fl::LogSummary s = summarize(d);
  fs::create_directories(dir);
  const fs::path csv = fs::path(dir) / "log.csv";
  {
    std::ofstream out(csv);
    fl::write_csv(d, out);
    if (!out) throw std::runtime_error(csv.string() + ": cannot be written");
  }
  {
    std::ofstream out(fs::path(dir) / "config.yaml");
    out << d.meta_value("config");
    std::ofstream js(fs::path(dir) / "log.json");
    js << info_json(files, d, s).dump(2) << '\n';
    if (!out || !js) throw std::runtime_error(dir + ": cannot be written");
  }
  std::printf("%s: %llu records, %zu channels, %llu lost, %llu CRC errors -> %s\n",
              files.front().c_str(), static_cast<unsigned long long>(s.records), d.channels.size(),
              static_cast<unsigned long long>(s.lost),
              static_cast<unsigned long long>(s.crc_errors), csv.string().c_str());
  if (figures) {
    const render::Result r = render::render_log_figure(csv, fs::path(dir) / "fig_log.png");
    if (!r) {
      std::cerr << "log export: " << r.error << '\n';
      return kExitInternal;
    }
  }
  return degraded(s) ? kExitRunFailed : kExitOk;
}

}  // namespace

Action add_log(CLI::App& app) {
  struct Options {
    std::vector<std::string> files;
    std::string csv;
    bool figures = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("log", "Read flight logs (wheeltwin-controller --log, run --log)");
  cmd->require_subcommand(1);
  auto* info = cmd->add_subcommand("info", "What a log holds: header, channels, records, losses");
  info->add_option("LOG", o->files, "Log file(s); several: segments of one log, in order")
      ->required()
      ->check(CLI::ExistingFile);
  auto* ex = cmd->add_subcommand("export", "Write a log as DIR/log.csv, log.json, config.yaml");
  ex->add_option("LOG", o->files, "Log file(s); several: segments of one log, in order")
      ->required()
      ->check(CLI::ExistingFile);
  ex->add_option("--csv", o->csv, "Output folder (created)")->required();
  ex->add_flag("--figures", o->figures, "Also write DIR/fig_log.png and .pdf (gnuplot)");
  return [o, info] {
    try {
      if (info->parsed()) {
        const fl::LogData d = read_logs(o->files);
        const fl::LogSummary s = summarize(d);
        print_info(o->files.size() == 1 ? o->files.front()
                                        : o->files.front() + " (+" +
                                              std::to_string(o->files.size() - 1) + " segments)",
                   d, s);
        return degraded(s) ? kExitRunFailed : kExitOk;
      }
      return export_log(o->files, o->csv, o->figures);
    } catch (const fl::LogError& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
  };
}

}  // namespace wheeltwin::cli
