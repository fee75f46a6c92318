#include "cartpole/app/replay.h"

#include <nlohmann/json.hpp>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include "cartpole/app/outside_controllers.h"
#include "cartpole/app/json_text.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/run_folder.h"
#include "cartpole/base/stream_compare.h"
#include "cartpole/sim/background_sink.h"

namespace cartpole {

namespace {

// A descriptor closed with its owner.
class OpenFile {
 public:
  OpenFile() = default;
  explicit OpenFile(int fd) : fd_(fd) {}
  ~OpenFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  OpenFile(OpenFile&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
  OpenFile& operator=(OpenFile&& o) noexcept {
    std::swap(fd_, o.fd_);
    return *this;
  }
  [[nodiscard]] int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

// The folder's files, opened together through one descriptor of the folder:
// what they hold is one published run, even while a `run --out` swaps a new
// run in and deletes the old (base/staged_dir.h): open files keep their
// bytes. A file missing meanwhile (the old folder half deleted) means
// opening the folder again, which then holds the new run.
struct RunSnapshot {
  std::vector<OpenFile> files = std::vector<OpenFile>(run_files().size());  // by RunFile
  std::vector<std::size_t> sizes = std::vector<std::size_t>(run_files().size());
};

std::size_t index(RunFile file) { return static_cast<std::size_t>(file); }

constexpr int kOpenAttempts = 20;

// Throws InputError naming `run_dir` and the missing or unreadable file.
RunSnapshot open_snapshot(const std::string& run_dir) {
  for (int attempt = 1;; ++attempt) {
    const OpenFile dir(::open(run_dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (dir.fd() < 0) throw InputError("RUN_DIR " + run_dir + ": not a directory");
    RunSnapshot snapshot;
    const char* missing = nullptr;
    for (const RunFileInfo& file : run_files()) {
      OpenFile f(::openat(dir.fd(), file.name, O_RDONLY | O_NONBLOCK | O_CLOEXEC));
      struct stat st {};
      if (f.fd() < 0 && errno == ENOENT) {
        missing = file.name;
        break;
      }
      if (f.fd() < 0 || ::fstat(f.fd(), &st) != 0 || !S_ISREG(st.st_mode)) {
        throw InputError(run_file_path(run_dir, file.id) + ": cannot read it as a file");
      }
      const std::size_t i = index(file.id);
      snapshot.sizes[i] = static_cast<std::size_t>(st.st_size);
      snapshot.files[i] = std::move(f);
    }
    if (missing == nullptr) return snapshot;
    if (attempt == kOpenAttempts) {
      const bool is_run = std::string(missing) != run_file_name(RunFile::kScenario);
      throw InputError("RUN_DIR " + run_dir + ": no " + missing + " in it" + (is_run ? "" : " (is it a run folder?)"));
    }
  }
}

// A file of the snapshot read whole (scenario.toml and summary.json, under
// kMaxTextInputBytes: checked before the run).
std::string read_whole(const RunSnapshot& snapshot, RunFile file, const std::string& run_dir) {
  const std::size_t i = index(file);
  std::string text(snapshot.sizes[i], '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(snapshot.files[i].fd(), text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(run_file_path(run_dir, file) + ": cannot read file (" + std::strerror(errno) + ")");
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  return text;
}

void check_size(const RunSnapshot& snapshot, RunFile file, const std::string& run_dir) {
  const std::size_t size = snapshot.sizes[index(file)];
  if (size > kMaxTextInputBytes) {
    throw InputError(run_file_path(run_dir, file) + ": " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(kMaxTextInputBytes >> 20) + " MiB allowed for this input");
  }
}

// The period an interrupted run stopped at (its summary's interrupted_at),
// so that the replay stops there too; none for any other run.
std::size_t interrupted_period(const std::string& summary_text, double control_period) {
  try {
    const auto summary = parse_json(summary_text);
    if (summary.at("status") != "interrupted" || !summary.at("interrupted_at").is_number()) {
      return std::numeric_limits<std::size_t>::max();
    }
    const double periods = summary.at("interrupted_at").get<double>() / control_period;
    if (!(periods >= 0.0 && periods < 9e15)) return std::numeric_limits<std::size_t>::max();
    return static_cast<std::size_t>(std::llround(periods));
  } catch (const std::exception&) {
    return std::numeric_limits<std::size_t>::max();  // replayed in full; the summary will differ
  }
}

// The replayed rows, formatted as trajectory.csv is and compared with the
// saved file as they come; the first difference sets `differs`, the stop
// token of the replay, so nothing after it is simulated.
class CsvComparingSink final : public TrajectorySink {
 public:
  CsvComparingSink(StreamCompare& compare, std::atomic<bool>& differs) : compare_(compare), differs_(differs) {}
  void write(const Trajectory& block, std::size_t count) override {
    if (compare_.differs()) return;
    if (!header_written_) append_csv_header(block, text_);
    header_written_ = true;
    append_csv_rows(block, 0, count, text_);
    if (!compare_.feed(text_)) differs_.store(true, std::memory_order_relaxed);
    text_.clear();
  }

 private:
  StreamCompare& compare_;
  std::atomic<bool>& differs_;
  std::string text_;
  bool header_written_ = false;
};

FileDifference named(RunFile file, const TextDifference& d) {
  return {run_file_name(file), d.line, d.column, d.saved, d.replayed};
}

bool differ(RunFile file, const std::string& saved, const std::string& replayed, ReplayResult& result) {
  result.compared.emplace_back(run_file_name(file));
  if (!first_difference(saved, replayed, result.first)) return false;
  result.first.file = run_file_name(file);
  result.identical = false;
  return true;
}

}  // namespace

bool first_difference(const std::string& a, const std::string& b, FileDifference& at) {
  const auto [ia, ib] = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  if (ia == a.end() && ib == b.end()) return false;
  const std::size_t offset = static_cast<std::size_t>(ia - a.begin());
  const std::size_t line_start = offset == 0 ? 0 : a.rfind('\n', offset - 1) == std::string::npos ? 0 : a.rfind('\n', offset - 1) + 1;
  const auto line_at = [line_start](const std::string& text) -> std::string {
    if (line_start >= text.size()) return {};
    const std::size_t end = text.find('\n', line_start);
    return text.substr(line_start, end == std::string::npos ? std::string::npos : end - line_start);
  };
  at.line = static_cast<std::size_t>(std::count(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(line_start), '\n')) + 1;
  at.column = offset - line_start + 1;
  at.saved = line_at(a);
  at.replayed = line_at(b);
  return true;
}

ReplayResult replay_run(const std::string& run_dir) {
  const RunSnapshot snapshot = open_snapshot(run_dir);
  // Every file but trajectory.csv is read whole, so one over the cap is
  // refused before the run; trajectory.csv is compared as the replay makes
  // its rows, whatever its length.
  std::vector<std::string> saved(run_files().size());
  for (const RunFileInfo& file : run_files()) {
    if (file.id != RunFile::kTrajectory) check_size(snapshot, file.id, run_dir);
  }
  for (const RunFileInfo& file : run_files()) {
    if (file.id != RunFile::kTrajectory) saved[index(file.id)] = read_whole(snapshot, file.id, run_dir);
  }
  const std::string scenario_path = run_file_path(run_dir, RunFile::kScenario);
  const RunPlan plan =
      compile(parse_run_scenario(saved[index(RunFile::kScenario)], scenario_path), scenario_path);
  ReplayResult result;
  // A different scenario.toml: no need to run.
  if (differ(RunFile::kScenario, saved[index(RunFile::kScenario)], plan.toml, result)) return result;

  StreamCompare csv(snapshot.files[index(RunFile::kTrajectory)].fd(), run_file_path(run_dir, RunFile::kTrajectory));
  std::atomic<bool> differs{false};
  CsvComparingSink comparing(csv, differs);
  RunOutcome outcome;
  {
    BackgroundSink background(comparing);
    outcome = run_plan(plan, &differs, &background, nullptr,
                       interrupted_period(saved[index(RunFile::kSummary)], plan.scenario.sim.control_period));
    background.finish();
  }
  result.compared.clear();
  for (const RunFileInfo& file : run_files()) {
    if (file.id != RunFile::kTrajectory) {
      if (differ(file.id, saved[index(file.id)], run_file_text(file.id, outcome), result)) return result;
      continue;
    }
    result.compared.emplace_back(file.name);
    if (!csv.finish()) {
      result.first = named(RunFile::kTrajectory, csv.difference());
      result.identical = false;
      return result;
    }
  }
  return result;
}

}  // namespace cartpole
