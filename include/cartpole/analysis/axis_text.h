#pragma once
// Units for the figures' axes, from the scenario schema: every key of the
// built-in scenario declares its unit once (scenario.h, KeyInfo).

#include <string>

namespace cartpole::analysis {

// " [m]" for track.half_length: the first part of the key's declared unit
// ("N, 0 = no saturation" gives " [N]"); empty for a key without a unit
// (a count, a choice) or one the built-in scenario does not know.
[[nodiscard]] std::string key_unit(const std::string& key);

}  // namespace cartpole::analysis
