#include "cartpole/app/controller_label.h"

#include <algorithm>
#include <cctype>

namespace cartpole {

std::string controller_label(const std::string& controller) {
  std::string label = controller;
  std::transform(label.begin(), label.end(), label.begin(), [](unsigned char c) { return std::toupper(c); });
  return label;
}

}  // namespace cartpole
