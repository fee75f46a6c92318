#pragma once
// A claims file (compare --claims FILE, audit --claims FILE): TOML, the
// claims of claims.h as an array of tables, in the order they are reported.
//
//   title = "My claims"            # optional: the report's section title ("Claims")
//   description = "..."            # optional: a paragraph under it
//   holds = "holds"                # optional: the verdict words
//   fails = "does not hold"
//
//   [[claim]]                      # a bound
//   name = "LQR settles fast"      # required, unique
//   controller = "lqr"
//   metric = "settling_time"       # a key of the metric table
//   below = 2.0                    # or above = ...; exactly one
//   plant = "bullet"               # optional: else every plant of the comparison
//
//   [[claim]]                      # a comparison
//   name = "LQR tracks better than SMC"
//   metric = "iae"                 # or a list: none worse, at least one better
//   better = "lqr"
//   than = "smc"
//   by = 0.1                       # optional, [0, 1): better by more than 10 %
//   tie = 0.05                     # optional, [0, 1): |advantage| <= 5 % is a tie
//
//   [[claim]]                      # the paper's estimation claim (claims.h)
//   name = "accurate disturbance estimation"
//   check = "estimation"
//   controller = "aftsmc-do"
//   floor_factor = 1.5             # optional
//   ratio = 0.2                    # optional
//
// A bad file: InputError, one line naming the file, the claim (its number
// and name), the key and what it allows.

#include <string>
#include <string_view>
#include <vector>

#include "cartpole/app/claims.h"

namespace cartpole {

[[nodiscard]] ClaimSet parse_claims(std::string_view toml_text, const std::string& origin);
[[nodiscard]] ClaimSet read_claims_file(const std::string& path);

// Every controller and plant the claims name is in the comparison's lists;
// else InputError naming the file, the claim, the key and the allowed names.
void check_claims_against(const ClaimSet& set, const std::vector<std::string>& controllers,
                          const std::vector<std::string>& plants);

}  // namespace cartpole
