#pragma once
// A compare folder built from short real runs (run_scenario + write_run) and
// a compare.json, for the report tests.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/atomic_file.h"
#include "fresh_dir.h"

namespace cartpole::analysis::testing {

inline const std::string kPaperScenario = std::string(CARTPOLE_ASSET_DIR) + "/scenarios/paper.toml";

inline std::string build_report_dir(const std::string& name, const std::vector<std::string>& controllers,
                                    const std::vector<std::string>& plants,
                                    const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  const fs::path dir = ::cartpole::testing::fresh_dir("report_" + name);
  nlohmann::ordered_json doc;
  doc["scenario"] = "paper.toml";
  doc["seed"] = 0;
  doc["controllers"] = controllers;
  doc["plants"] = plants;
  doc["runs"] = nlohmann::ordered_json::array();
  for (const std::string& c : controllers) {
    for (const std::string& p : plants) {
      Scenario s = load_builtin_scenario(kPaperScenario);
      for (const std::string& o : overrides) apply_override(s, o);
      s.select_controller(c);
      s.select_plant(p);
      const RunOutcome run = run_scenario(s);
      write_run((dir / (c + "-" + p)).string(), run);
      doc["runs"].push_back({{"controller", c}, {"plant", p}, {"dir", c + "-" + p},
                             {"status", to_string(run.result.status)}, {"metrics", metrics_json(run)}});
    }
  }
  write_file_atomically((dir / "compare.json").string(), doc.dump(2));
  return dir.string();
}

inline bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace cartpole::analysis::testing
