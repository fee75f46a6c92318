#pragma once
// JSON text to a document, in one translation unit: nlohmann's parser
// (lexer, SAX builder, its exceptions) costs ~5 s of compile time in every
// file that calls parse(), and a file that only reads a parsed document
// needs none of it.

#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace cartpole {

enum class OnJsonError {
  kThrow,      // nlohmann::json::parse_error
  kDiscarded,  // a value whose is_discarded() is true
};

[[nodiscard]] nlohmann::json parse_json(std::string_view text, OnJsonError on_error = OnJsonError::kThrow);
// Keys in the order of the text.
[[nodiscard]] nlohmann::ordered_json parse_ordered_json(std::string_view text,
                                                        OnJsonError on_error = OnJsonError::kThrow);

}  // namespace cartpole
