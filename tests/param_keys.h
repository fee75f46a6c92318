#pragma once
// Collects the keys and units a describe_params overload declares, so tests
// can check a controller's schema.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cartpole/base/params.h"

namespace cartpole::test {

class KeyRecorder final : public ParamVisitor {
 public:
  void real(const std::string& key, double&, const Range&, std::string_view unit) override {
    keys.push_back(key);
    units.emplace_back(unit);
  }
  void integer(const std::string& key, std::uint64_t&, std::uint64_t, std::uint64_t) override { keys.push_back(key); }
  void choice(const std::string& key, int&, const std::vector<std::string_view>&) override {
    keys.push_back(key);
  }
  void text(const std::string& key, std::string&) override { keys.push_back(key); }
  void boolean(const std::string& key, bool&) override { keys.push_back(key); }

  std::vector<std::string> keys;
  std::vector<std::string> units;
};

inline KeyRecorder record_keys(ParamSet params) {
  KeyRecorder recorder;
  params.visit(recorder);
  return recorder;
}

}  // namespace cartpole::test
