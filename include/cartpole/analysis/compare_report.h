#pragma once
// COMPARE_DIR/report.md: a readable account of a compare folder
// (compare_set.h) with
//   - the run set-up, from a run's scenario (duration, steps,
//     initial state, reference, disturbance, nominal model, every gain),
//   - the metrics of every run side by side, with units,
//   - the figures of compare_figures.h as image links (a note instead where
//     a PNG was not drawn),
//   - the model-vs-engine divergence of compare.json,
//   - the claims compare judged (compare.json "claims", app/claims.h): one
//     verdict line per claim and plant with its margin and numbers; no
//     section when the comparison judged none.
// Works with whatever controllers and plants are present.

#include <string>

#include "cartpole/analysis/compare_set.h"

namespace cartpole::analysis {

// The report text of a comparison (the set's folder holds its figures).
[[nodiscard]] std::string compare_report_markdown(const CompareSet& set);
// Writes SET.dir/report.md atomically (call write_compare_figures first for
// the PNGs it links).
void write_compare_report(const CompareSet& set);
// The same of a compare folder on disk (read_compare_set). Throws InputError
// for a missing or malformed compare folder.
[[nodiscard]] std::string compare_report_markdown(const std::string& compare_dir);
void write_compare_report(const std::string& compare_dir);

}  // namespace cartpole::analysis
