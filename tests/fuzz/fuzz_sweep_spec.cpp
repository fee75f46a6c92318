#include <nlohmann/json.hpp>
#include <charconv>
#include <string>
#include <string_view>

#include "cartpole/analysis/sweep_spec.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/base/errors.h"
#include "fuzz_targets.h"

namespace cartpole::fuzz {

int sweep_spec(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  analysis::SweepSpec spec;
  try {
    while (!text.empty()) {
      const std::size_t nl = text.find('\n');
      const std::string_view line = text.substr(0, nl);
      text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
      if (line.substr(0, 5) == "grid ") spec.grid.push_back(analysis::parse_grid_axis(line.substr(5)));
      if (line.substr(0, 7) == "random ") spec.random.push_back(analysis::parse_random_param(line.substr(7)));
      if (line.substr(0, 6) == "shard ") (void)analysis::parse_shard(line.substr(6));
      if (line.substr(0, 8) == "samples ") {
        std::uint64_t n = 1;
        const std::string_view v = line.substr(8);
        (void)std::from_chars(v.data(), v.data() + v.size(), n);
        spec.samples = n;
      }
    }
    const Scenario base = default_scenario();
    analysis::validate_sweep_spec(spec, base);
    const analysis::SweepSpec back = analysis::sweep_spec_from_json(analysis::to_json(spec), "fuzz");
    if (back.points() > 0) {
      (void)spec.point(0);
      (void)spec.point(spec.points() - 1);
    }
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace cartpole::fuzz
