#include "wheeltwin/batch/referenced_files.hpp"

#include <map>
#include <set>

#include "wheeltwin/model/chair_model.hpp"
#include "wheeltwin/runtime/runtime_config.hpp"
#include "wheeltwin/scenario/yaml_reader.hpp"

namespace wheeltwin::batch {
namespace {

// "file:line:column" of block.key (or of key when block is empty) in a scenario file
std::string location(const std::string& file, const char* block, const char* key) {
  YAML::Node n;
  try {
    const YAML::Node root = scenario::load_document_file(file);
    n = block[0] ? root[block][key] : root[key];
  } catch (const std::exception&) {
    return file + ":1:1";
  }
  const YAML::Mark m = n.Mark();
  return file + ":" + std::to_string(m.line >= 0 ? m.line + 1 : 1) + ":" +
         std::to_string(m.column >= 0 ? m.column + 1 : 1);
}

}  // namespace

std::vector<std::string> referenced_file_errors(const RunPlan& plan) {
  std::vector<std::string> out;
  std::map<std::string, std::string> model_error, config_error;  // by path: "" when it loads
  std::set<std::pair<std::string, std::string>> reported;        // (scenario file, key)
  for (const RunSpec& r : plan.runs) {
    const scenario::Scenario& s = r.scenario;
    const std::string model = s.model.string();
    if (!model_error.count(model)) {
      try {
        model::load_chair_model(s.model);
        model_error[model] = "";
      } catch (const std::exception& e) {
        model_error[model] = e.what();
      }
    }
    if (!model_error[model].empty() && reported.insert({r.file, "model"}).second) {
      out.push_back(location(r.file, "", "model") + ": model = " + model +
                    ": cannot be loaded: " + model_error[model]);
    }
    if (s.deploy.config.empty()) continue;
    const std::string config = s.deploy.config.string();
    if (!config_error.count(config)) {
      try {
        runtime::load_config(config);
        config_error[config] = "";
      } catch (const std::exception& e) {
        config_error[config] = e.what();
      }
    }
    if (!config_error[config].empty() && reported.insert({r.file, "deploy.config"}).second) {
      out.push_back(location(r.file, "deploy", "config") + ": deploy.config = " + config +
                    ": rejected by the chair runtime: " + config_error[config]);
    }
  }
  return out;
}

}  // namespace wheeltwin::batch
