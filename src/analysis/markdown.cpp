#include "cartpole/analysis/markdown.h"

#include <sstream>

namespace cartpole::analysis {

std::string md_cell(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '|' && (i == 0 || text[i - 1] != '\\')) {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::vector<std::string> md_row_cells(std::string_view line) {
  std::vector<std::string> cells;
  std::string_view s = line;
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.remove_suffix(1);
  if (!s.empty() && s.front() == '|') s.remove_prefix(1);
  if (!s.empty() && s.back() == '|' && !(s.size() >= 2 && s[s.size() - 2] == '\\')) s.remove_suffix(1);
  std::string cell;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '|') {
      cell += "\\|";
      ++i;
    } else if (s[i] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += s[i];
    }
  }
  cells.push_back(cell);
  return cells;
}

namespace {

bool is_table_line(const std::string& line) {
  const auto first = line.find_first_not_of(' ');
  return first != std::string::npos && line[first] == '|';
}

bool is_delimiter(const std::vector<std::string>& cells) {
  for (const std::string& c : cells) {
    bool dash = false;
    for (char ch : c) {
      if (ch == '-') dash = true;
      else if (ch != ':' && ch != ' ') return false;
    }
    if (!dash) return false;
  }
  return true;
}

}  // namespace

std::vector<std::string> md_table_problems(std::string_view markdown) {
  std::vector<std::string> problems;
  std::istringstream in{std::string(markdown)};
  std::string line;
  std::size_t number = 0;
  std::size_t columns = 0;
  std::size_t row_in_table = 0;
  bool in_code = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("```", 0) == 0) in_code = !in_code;
    if (in_code || !is_table_line(line)) {
      row_in_table = 0;
      continue;
    }
    const std::vector<std::string> cells = md_row_cells(line);
    ++row_in_table;
    if (row_in_table == 1) {
      columns = cells.size();
      continue;
    }
    if (row_in_table == 2 && !is_delimiter(cells)) {
      problems.push_back("line " + std::to_string(number) + ": a table without a delimiter row: " + line);
    }
    if (cells.size() != columns) {
      problems.push_back("line " + std::to_string(number) + ": " + std::to_string(cells.size()) +
                         " cells, the header has " + std::to_string(columns) + ": " + line);
    }
  }
  return problems;
}

}  // namespace cartpole::analysis
