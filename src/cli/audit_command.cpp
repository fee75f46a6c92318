// cartpole audit SCENARIO [--plants P,Q,...] [--set KEY=VALUE]... [--jobs N] [--out DIR]
#include <nlohmann/json.hpp>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cartpole/analysis/audit.h"
#include "cartpole/analysis/progress.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/claims_file.h"
#include "cartpole/app/claims_output.h"
#include "cartpole/base/output_folder.h"
#include "commands.h"

namespace cartpole::cli {

int audit_command(const AuditOptions& o, const std::atomic<bool>* stop) {
  analysis::AuditSpec spec;
  spec.scenario_path = o.scenario;
  Scenario scenario = load_builtin_scenario(o.scenario);
  for (const std::string& assignment : o.overrides) apply_override(scenario, assignment);
  spec.base = compile(scenario, o.scenario);  // a bad URDF fails here, before any run
  for (const std::string& p : o.plants) spec.plants.push_back(spec.base.scenario.registry->plants.at(p, "--plants").name);
  spec.jobs = o.jobs;
  // The claims, their controllers and plants checked before any folder exists.
  spec.claims = read_claims_file(o.claims.empty() ? paper_claims_path() : o.claims);
  analysis::check_audit_spec(spec);
  spec.stop = stop;
  const OutputFolder folder = claim_output_folder(
      {o.out, "renders/" + std::filesystem::path(o.scenario).stem().string() + "/audit", "audit"});
  spec.out_dir = folder.path;
  analysis::ProgressLine progress("audit", analysis::audit_runs(spec));
  const nlohmann::ordered_json doc = analysis::run_audit(spec, progress);
  progress.finish(analysis::audit_runs(spec));
  for (const auto& c : doc["claims"]) {
    std::printf("%-34s %-7s baseline %-15s holds %zu/%zu\n", c["claim"].get<std::string>().c_str(),
                c["plant"].get<std::string>().c_str(), c["baseline"].get<std::string>().c_str(),
                c["holds"].get<std::size_t>(), c["decided"].get<std::size_t>());
  }
  if (doc["status"] == "interrupted") {
    std::printf("interrupted: audit.json says \"status\": \"interrupted\"; unfinished runs count as such\n");
  }
  std::printf("-> %s/audit.md, %s/audit.json\n", spec.out_dir.c_str(), spec.out_dir.c_str());
  return 0;
}

}  // namespace cartpole::cli
