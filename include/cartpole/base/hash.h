#pragma once
// FNV-1a 64: a fast, stable fingerprint of a text (not a cryptographic hash).

#include <cstdint>
#include <string>
#include <string_view>

namespace cartpole {

[[nodiscard]] std::uint64_t fnv1a64(std::string_view text);
// "fnv1a64:" followed by 16 lower-case hex digits.
[[nodiscard]] std::string fnv1a64_tag(std::string_view text);

}  // namespace cartpole
