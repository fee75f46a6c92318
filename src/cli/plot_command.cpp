// cartpole plot RUN_DIR... [--signals theta,u,x] [--labels A,B] --out DIR
#include <cstdio>
#include <string>
#include <vector>

#include "cartpole/analysis/run_overlay.h"
#include "cartpole/app/run_output.h"
#include "commands.h"

namespace cartpole::cli {

int plot_command(const PlotOptions& o) {
  check_output_dir(o.out, "--out");
  analysis::OverlayOptions overlay;
  overlay.run_dirs = o.dirs;
  overlay.signals = o.signals;
  overlay.labels = o.labels;
  overlay.out = o.out;
  const analysis::OverlayResult r = analysis::write_run_overlay(overlay);
  for (std::size_t i = 0; i < o.dirs.size(); ++i) std::printf("%s: %s\n", o.dirs[i].c_str(), r.labels[i].c_str());
  if (r.gnuplot_missing) std::fprintf(stderr, "note: %s\n", analysis::Gnuplot::missing_message().c_str());
  std::printf("%zu figures -> %s\n", r.drawn.size(), o.out.c_str());
  return 0;
}

}  // namespace cartpole::cli
