#include <string>
#include <string_view>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/base/errors.h"
#include "cartpole/scenario/scenario.h"
#include "fuzz_targets.h"

namespace cartpole::fuzz {

int scenario(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  while (text.substr(0, 5) == "#set ") {
    const std::size_t nl = text.find('\n');
    overrides.emplace_back(text.substr(5, nl == std::string_view::npos ? std::string_view::npos : nl - 5));
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
  }
  try {
    Scenario s = parse_scenario(text, "fuzz.toml", builtin_registry());
    for (const std::string& o : overrides) apply_override(s, o);
    validate_scenario(s, "fuzz.toml");
    (void)parse_scenario(to_toml(s), "fuzz-resolved.toml", builtin_registry());  // the resolved scenario reads back
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace cartpole::fuzz
