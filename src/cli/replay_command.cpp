// cartpole replay RUN_DIR: re-run a saved run; exit 0 when every file is
// byte-identical, 4 naming the first differing file, line and column.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "cartpole/app/json_text.h"
#include "cartpole/app/provenance.h"
#include "cartpole/app/replay.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/run_folder.h"
#include "commands.h"

namespace cartpole::cli {

namespace {

// A different build explains a difference; say so.
void note_other_build(const std::string& run_dir) {
  try {
    const auto summary = parse_json(read_file(run_file_path(run_dir, RunFile::kSummary)));
    const std::string saved = summary.at("provenance").at("version").get<std::string>();
    if (saved != build_version()) {
      std::fprintf(stderr, "note: the run was made by %s, this is %s\n", saved.c_str(), build_version());
    }
  } catch (const std::exception&) {
    std::fprintf(stderr, "note: the saved summary.json has no provenance (an older build?)\n");
  }
}

}  // namespace

int replay_command(const std::string& run_dir) {
  const ReplayResult r = replay_run(run_dir);
  if (r.identical) {
    std::printf("replay %s: identical (", run_dir.c_str());
    for (std::size_t i = 0; i < r.compared.size(); ++i) std::printf("%s%s", i ? ", " : "", r.compared[i].c_str());
    std::printf(")\n");
    return 0;
  }
  std::fprintf(stderr, "error: replay %s: %s differs at line %zu, column %zu\n  saved:    %s\n  replayed: %s\n",
               run_dir.c_str(), r.first.file.c_str(), r.first.line, r.first.column, r.first.saved.c_str(),
               r.first.replayed.c_str());
  note_other_build(run_dir);
  return 4;
}

}  // namespace cartpole::cli
