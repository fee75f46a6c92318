#include "cartpole/app/seed_statistics.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "cartpole/base/mean_interval.h"
#include "cartpole/sim/stopped_text.h"

namespace cartpole {

namespace {

// The first seed that stopped early, as the tables say it.
std::optional<std::string> stopped(const std::vector<ClaimSeed>& seeds) {
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const ClaimSeed& s = seeds[k];
    if (s.status != "ok" && s.status != "fell" && s.stopped_at) {
      return stopped_text(s.status, *s.stopped_at) + " on seed " + std::to_string(k);
    }
  }
  return std::nullopt;
}

// The values of a metric over the seeds; empty if any seed has none.
std::vector<double> values(const std::vector<ClaimSeed>& seeds, MetricId id, std::size_t& missing) {
  std::vector<double> out;
  missing = 0;
  for (const ClaimSeed& s : seeds) {
    const auto v = s.metrics[id];
    if (v && std::isfinite(*v)) {
      out.push_back(*v);
    } else {
      ++missing;
    }
  }
  return out;
}

// A cell over the seeds: what stopped it or what is missing, else the
// statistics as `format` writes them.
template <class Format>
std::string statistics_cell(const std::vector<ClaimSeed>& seeds, MetricId id, const Format& format) {
  if (const auto s = stopped(seeds)) return *s;
  std::size_t missing = 0;
  const std::vector<double> v = values(seeds, id, missing);
  if (v.empty()) return "—";
  if (missing > 0) return "none on " + std::to_string(missing) + " of " + std::to_string(seeds.size()) + " seeds";
  return format(mean_interval(v));
}

}  // namespace

Scenario with_seed(Scenario scenario, std::size_t k) {
  scenario.disturbance_seed += k;
  scenario.sensor.seed += k;
  return scenario;
}

std::string seed_folder(std::size_t k) { return k == 0 ? std::string() : "seeds/" + std::to_string(k); }

std::string seed_statistics_note(std::size_t seeds) {
  return "Each run repeated with " + std::to_string(seeds) +
         " seeds: seed k adds k to disturbance.seed and to sensor.seed (seed 0 is the scenario's own; seed k's "
         "folders are in seeds/<k>/). Each cell: mean ± sample standard deviation (the 95 % Student-t interval of "
         "the mean); a run with a seed that stopped early has none, the cell says which seed.";
}

std::string seed_statistics_text(const std::vector<ClaimSeed>& seeds, MetricId id) {
  return statistics_cell(seeds, id, [](const MeanInterval& m) {
    char text[96];
    std::snprintf(text, sizeof text, "%.4g ± %.2g (%.4g .. %.4g)", m.mean, m.sd, m.lo, m.hi);
    return std::string(text);
  });
}

std::string seed_mean_text(const std::vector<ClaimSeed>& seeds, MetricId id) {
  return statistics_cell(seeds, id, [](const MeanInterval& m) {
    char text[64];
    std::snprintf(text, sizeof text, "%.4g ± %.2g", m.mean, (m.hi - m.lo) / 2.0);
    return std::string(text);
  });
}

nlohmann::ordered_json seed_statistics_json(const std::vector<ClaimSeed>& seeds) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  const bool any_stopped = stopped(seeds).has_value();
  for (const MetricInfo& info : metric_table()) {
    std::size_t missing = 0;
    const std::vector<double> v = values(seeds, info.id, missing);
    if (any_stopped || v.empty() || missing > 0) {
      j[info.key] = nullptr;
      continue;
    }
    const MeanInterval m = mean_interval(v);
    j[info.key] = {{"n", m.n}, {"mean", m.mean}, {"sd", m.sd}, {"ci95_lo", m.lo}, {"ci95_hi", m.hi}};
  }
  return j;
}

std::string seed_statistics_markdown(const std::vector<std::string>& columns,
                                     const std::vector<std::vector<ClaimSeed>>& runs,
                                     const std::vector<MetricId>& order) {
  std::ostringstream md;
  md << "| metric [unit] |";
  for (const std::string& c : columns) md << ' ' << c << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) md << "---|";
  md << '\n';
  for (const MetricId id : order) {
    const MetricInfo& info = metric_info(id);
    md << "| " << info.key << " [" << info.unit << "] |";
    for (const std::vector<ClaimSeed>& seeds : runs) md << ' ' << seed_statistics_text(seeds, id) << " |";
    md << '\n';
  }
  return md.str();
}

}  // namespace cartpole
