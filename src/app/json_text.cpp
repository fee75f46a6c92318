#include "cartpole/app/json_text.h"
#include <nlohmann/json.hpp>

namespace cartpole {

nlohmann::json parse_json(std::string_view text, OnJsonError on_error) {
  return nlohmann::json::parse(text, nullptr, on_error == OnJsonError::kThrow);
}

nlohmann::ordered_json parse_ordered_json(std::string_view text, OnJsonError on_error) {
  return nlohmann::ordered_json::parse(text, nullptr, on_error == OnJsonError::kThrow);
}

}  // namespace cartpole
