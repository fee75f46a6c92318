#pragma once
// A pre-scan of TOML text before it reaches the TOML library: tables and
// arrays may nest at most kMaxTomlNesting deep, so that no input can exhaust
// the parser's stack (toml++ recurses per level). Each part of a table header
// or dotted key is a level, as is each array and inline table; brackets, braces
// and dots inside strings and comments are not.

#include <cstddef>
#include <string>
#include <string_view>

namespace cartpole {

inline constexpr std::size_t kMaxTomlNesting = 32;

// Throws InputError "<origin>:<line>: ... nested deeper than 32" on deeper input.
void check_toml_nesting(std::string_view text, const std::string& origin);

}  // namespace cartpole
