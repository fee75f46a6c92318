#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/sim/trajectory.h"
#include "cartpole/sim/trajectory_csv_reader.h"

namespace cartpole {

std::string bending_column_name(std::size_t joint) { return "bend_" + std::to_string(joint + 1); }

Trajectory::Trajectory(const std::vector<std::string>& signal_names) {
  names_.assign(kBaseColumnNames.begin(), kBaseColumnNames.end());
  names_.insert(names_.end(), signal_names.begin(), signal_names.end());
}

Trajectory::Trajectory(const Trajectory& other) : names_(other.names_) {
  capacity_ = other.rows_;
  rows_ = other.rows_;
  values_ = std::make_unique_for_overwrite<double[]>(capacity_ * names_.size());
  copy_rows(other.values_.get(), other.capacity_);
}

Trajectory& Trajectory::operator=(const Trajectory& other) {
  if (this != &other) *this = Trajectory(other);
  return *this;
}

std::optional<std::size_t> Trajectory::find(std::string_view name) const {
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (names_[c] == name) return c;
  }
  return std::nullopt;
}

std::optional<std::span<const double>> Trajectory::column_named(std::string_view name) const {
  const std::optional<std::size_t> c = find(name);
  if (!c) return std::nullopt;
  return column(*c);
}

void Trajectory::copy_rows(const double* from, std::size_t from_capacity) {
  for (std::size_t c = 0; c < names_.size(); ++c) {
    std::copy_n(from + c * from_capacity, rows_, values_.get() + c * capacity_);
  }
}

void Trajectory::regrow(std::size_t capacity) {
  // Not value-initialised: only the first rows_ of each column are ever read.
  std::unique_ptr<double[]> old =
      std::exchange(values_, std::make_unique_for_overwrite<double[]>(capacity * names_.size()));
  const std::size_t old_capacity = std::exchange(capacity_, capacity);
  copy_rows(old.get(), old_capacity);
}

void Trajectory::reserve(std::size_t rows) {
  if (rows > capacity_) regrow(rows);
}

double* Trajectory::next_row() {
  if (rows_ == capacity_) regrow(std::max<std::size_t>(64, 2 * capacity_));
  return values_.get() + rows_;
}

std::size_t Trajectory::add_row() {
  double* value = next_row();
  for (std::size_t c = 0; c < names_.size(); ++c, value += capacity_) {
    *value = std::numeric_limits<double>::quiet_NaN();
  }
  return rows_++;
}

std::size_t Trajectory::add_row(const std::array<double, kBaseColumnCount>& loop, std::span<const double> signals) {
  if (kBaseColumnCount + signals.size() != names_.size()) {
    throw std::logic_error("Trajectory::add_row: " + std::to_string(signals.size()) + " signal values for " +
                           std::to_string(names_.size() - kBaseColumnCount) + " signal columns");
  }
  double* value = next_row();
  for (const double v : loop) {
    *value = v;
    value += capacity_;
  }
  for (const double v : signals) {
    *value = v;
    value += capacity_;
  }
  return rows_++;
}

void Trajectory::copy_row(std::size_t from, std::size_t to) {
  for (std::size_t c = 0; c < names_.size(); ++c) values_[c * capacity_ + to] = values_[c * capacity_ + from];
}

void Trajectory::truncate(std::size_t rows) { rows_ = std::min(rows, rows_); }

void append_csv_header(const Trajectory& trajectory, std::string& out) {
  for (std::size_t c = 0; c < trajectory.column_count(); ++c) {
    if (c > 0) out.push_back(',');
    out.append(trajectory.column_name(c));
  }
  out.push_back('\n');
}

namespace {

// The loop column whose value a column most often repeats in its row: a
// measurement equals the truth when the sensor is exact, the command the
// applied force without an actuator model. Such a field's text is copied
// from its twin's when the two values are the same bits (so -0 and 0 stay
// apart), instead of being formatted twice: 5 of a paper row's 20 fields.
constexpr std::size_t kNoTwin = kBaseColumnCount;
constexpr std::array<std::size_t, kBaseColumnCount> kTwinOf = [] {
  std::array<std::size_t, kBaseColumnCount> twin{};
  twin.fill(kNoTwin);
  const auto set = [&twin](Column c, Column of) {
    // The twin's text must already be in the row: an earlier column.
    if (of >= c) throw std::logic_error("kTwinOf: a twin after its column");
    twin[static_cast<std::size_t>(c)] = static_cast<std::size_t>(of);
  };
  set(Column::kXMeas, Column::kX);
  set(Column::kXDotMeas, Column::kXDot);
  set(Column::kThetaMeas, Column::kTheta);
  set(Column::kThetaDotMeas, Column::kThetaDot);
  set(Column::kUCommand, Column::kU);
  return twin;
}();

}  // namespace

void append_csv_rows(const Trajectory& trajectory, std::size_t first, std::size_t count, std::string& out) {
  // The shortest round-trip form of a double has at most 24 characters;
  // with its separator a field needs at most 25. Each row gets room for its
  // widest form, its digits go straight into it, and the rest is cut off:
  // only one row's worth of bytes is ever written beyond the text.
  constexpr std::size_t kMaxField = 25;
  const std::size_t columns = trajectory.column_count();
  const std::size_t row_room = columns * kMaxField + 1;
  // Where each loop column's text lies in the row being written.
  std::array<std::string_view, kBaseColumnCount> text{};
  for (std::size_t r = first; r < first + count; ++r) {
    const std::size_t start = out.size();
    out.resize(start + row_room);
    char* p = out.data() + start;
    for (std::size_t c = 0; c < columns; ++c) {
      if (c > 0) *p++ = ',';
      const double v = trajectory.column(c)[r];
      char* const field = p;
      if (!std::isnan(v)) {
        const std::size_t twin = c < kBaseColumnCount ? kTwinOf[c] : kNoTwin;
        if (twin != kNoTwin &&
            std::bit_cast<std::uint64_t>(v) == std::bit_cast<std::uint64_t>(trajectory.column(twin)[r])) {
          p = std::copy(text[twin].begin(), text[twin].end(), p);
        } else {
          p = std::to_chars(p, p + kMaxField, v).ptr;
        }
      }
      if (c < kBaseColumnCount) text[c] = std::string_view(field, static_cast<std::size_t>(p - field));
    }
    *p++ = '\n';
    out.resize(static_cast<std::size_t>(p - out.data()));
  }
}

void write_trajectory_csv(const Trajectory& trajectory, std::string& out) {
  out.clear();
  // ~16 bytes per field is typical for shortest round-trip doubles.
  out.reserve((trajectory.rows() + 1) * trajectory.column_count() * 16);
  append_csv_header(trajectory, out);
  append_csv_rows(trajectory, 0, trajectory.rows(), out);
}

namespace {

std::string_view next_field(std::string_view& line) {
  const std::size_t comma = line.find(',');
  const std::string_view field = line.substr(0, comma);
  line = comma == std::string_view::npos ? std::string_view{} : line.substr(comma + 1);
  return field;
}

std::string where(const std::string& path, std::size_t line_number) {
  return path + ":" + std::to_string(line_number);
}

}  // namespace

namespace csv_detail {

CsvLayout parse_csv_header(std::string_view header, const std::string& path) {
  if (header.empty()) throw InputError(path + ": empty file, expected a trajectory.csv header");
  std::vector<std::string> names;
  while (true) {
    names.emplace_back(next_field(header));
    if (header.empty()) break;
  }
  CsvLayout layout;
  for (const std::string& name : names) {
    bool base = false;
    for (std::string_view b : kBaseColumnNames) base = base || b == name;
    if (!base) layout.signals.push_back(name);
  }
  const Trajectory columns(layout.signals);
  for (const std::string& name : names) layout.mapping.push_back(*columns.find(name));
  if (std::find(names.begin(), names.end(), "t") == names.end()) {
    throw InputError(path + ": header has no 't' column");
  }
  return layout;
}

void parse_csv_row(std::string_view line, const CsvLayout& layout, const std::string& path,
                   std::size_t line_number, Trajectory& trajectory, std::size_t row) {
  // Every row has the header's cells: a short or long row is a damaged file.
  const std::size_t cells = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  if (cells != layout.mapping.size()) {
    throw InputError(where(path, line_number) + ": " + std::to_string(cells) + " cells, the header has " +
                     std::to_string(layout.mapping.size()));
  }
  for (std::size_t f = 0; f < layout.mapping.size(); ++f) {
    const std::string_view field = next_field(line);
    if (field.empty()) continue;
    double value = 0.0;
    const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
    if (result.ec != std::errc() || result.ptr != field.data() + field.size()) {
      throw InputError(where(path, line_number) + ": field " + std::to_string(f + 1) + " is not a number: '" +
                       std::string(field) + "'");
    }
    trajectory.set(row, layout.mapping[f], value);
  }
}

}  // namespace csv_detail

Trajectory read_trajectory_csv(const std::string& path) {
  return parse_trajectory_csv(read_file(path, kMaxDataInputBytes), path);
}

Trajectory parse_trajectory_csv(std::string_view text, const std::string& path) {
  std::string_view rest(text);
  bool terminated = true;  // whether the line just read ended with '\n'
  const auto next_line = [&rest, &terminated]() {
    const std::size_t nl = rest.find('\n');
    terminated = nl != std::string_view::npos;
    std::string_view line = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  };

  const csv_detail::CsvLayout layout = csv_detail::parse_csv_header(next_line(), path);
  Trajectory trajectory(layout.signals);
  std::size_t line_number = 1;
  while (!rest.empty()) {
    const std::string_view line = next_line();
    ++line_number;
    if (!terminated) throw InputError(where(path, line_number) + ": truncated last line (no newline at its end)");
    csv_detail::parse_csv_row(line, layout, path, line_number, trajectory, trajectory.add_row());
  }
  return trajectory;
}

}  // namespace cartpole
