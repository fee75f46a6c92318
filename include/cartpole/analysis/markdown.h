#pragma once
// Markdown helpers for generated reports.

#include <string>
#include <string_view>
#include <vector>

namespace cartpole::analysis {

// A table cell: '|' escaped as "\|" (so |e1| does not split the cell) and
// line breaks replaced by spaces.
[[nodiscard]] std::string md_cell(std::string_view text);

// The cells of one table row "| a | b \| c |" (escaped pipes kept in the cell).
[[nodiscard]] std::vector<std::string> md_row_cells(std::string_view line);

// Every pipe table of `markdown` whose rows do not all have the header's
// cell count, or whose second line is not a delimiter row: one message each,
// naming the line. Empty when every table is well formed.
[[nodiscard]] std::vector<std::string> md_table_problems(std::string_view markdown);

}  // namespace cartpole::analysis
