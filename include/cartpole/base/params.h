#pragma once
// Parameter schemas. A component (controller, plant, reference, disturbance)
// keeps its parameters in a plain struct P with defaults, and describes each
// field once, in its own file, with
//   void describe_params(P& params, ParamVisitor& visitor);
// naming the key (relative to the component's TOML table), the allowed range
// and the unit. That one description drives parsing, --set, the resolved
// scenario.toml, `list`, every --help text and every error message.
// ParamSet holds any such struct by value, type-erased, so a scenario can hold
// the parameters of components it does not know at compile time.

#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>
#include <utility>
#include <vector>

namespace cartpole {

// An interval of allowed values, e.g. (0, 1) or [0, inf).
struct Range {
  double lo;
  double hi;
  bool lo_open;
  bool hi_open;
  bool allow_nan = false;  // NaN means "take from elsewhere" (truth from the URDF)

  [[nodiscard]] bool contains(double v) const;
  // "a finite number in (0, inf)".
  [[nodiscard]] std::string describe() const;
};

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr Range kPositive{0.0, kInfinity, true, true};
inline constexpr Range kNonNegative{0.0, kInfinity, false, true};
inline constexpr Range kAnyReal{-kInfinity, kInfinity, true, true};
inline constexpr Range kUnitOpen{0.0, 1.0, true, true};
inline constexpr Range kUnitClosed{0.0, 1.0, false, false};
inline constexpr Range kAboveOne{1.0, kInfinity, true, true};

// The largest integer a TOML file can hold.
inline constexpr std::uint64_t kTomlIntegerMax = 9223372036854775807ULL;

class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  virtual void real(const std::string& key, double& value, const Range& range,
                    std::string_view unit) = 0;
  // An integer in [min, max].
  virtual void integer(const std::string& key, std::uint64_t& value, std::uint64_t min, std::uint64_t max) = 0;
  // `index` selects one of `names`.
  virtual void choice(const std::string& key, int& index,
                      const std::vector<std::string_view>& names) = 0;
  virtual void text(const std::string& key, std::string& value) = 0;
  virtual void boolean(const std::string& key, bool& value) = 0;
};

// An enum field as a choice of names in enumerator order.
template <class Enum>
void visit_choice(ParamVisitor& v, const std::string& key, Enum& value,
                  const std::vector<std::string_view>& names) {
  int index = static_cast<int>(value);
  v.choice(key, index, names);
  value = static_cast<Enum>(index);
}

// Forwards to another visitor with "<prefix>" put before every key.
class PrefixedVisitor final : public ParamVisitor {
 public:
  PrefixedVisitor(ParamVisitor& inner, std::string prefix)
      : inner_(inner), prefix_(std::move(prefix)) {}
  void real(const std::string& key, double& value, const Range& range,
            std::string_view unit) override {
    inner_.real(prefix_ + key, value, range, unit);
  }
  void integer(const std::string& key, std::uint64_t& value, std::uint64_t min, std::uint64_t max) override {
    inner_.integer(prefix_ + key, value, min, max);
  }
  void choice(const std::string& key, int& index,
              const std::vector<std::string_view>& names) override {
    inner_.choice(prefix_ + key, index, names);
  }
  void text(const std::string& key, std::string& value) override {
    inner_.text(prefix_ + key, value);
  }
  void boolean(const std::string& key, bool& value) override {
    inner_.boolean(prefix_ + key, value);
  }

 private:
  ParamVisitor& inner_;
  std::string prefix_;
};

// Parameters of a component without any.
struct NoParams {};
inline void describe_params(NoParams&, ParamVisitor&) {}

// A parameter struct of any type with a describe_params overload, held by
// value (copying a ParamSet copies the struct).
class ParamSet {
 public:
  ParamSet() : ParamSet(NoParams{}) {}
  template <class P>
  explicit ParamSet(P params) : held_(std::make_unique<Held<P>>(std::move(params))) {}
  ParamSet(const ParamSet& other) : held_(other.held_->clone()) {}
  ParamSet& operator=(const ParamSet& other) {
    if (this != &other) held_ = other.held_->clone();
    return *this;
  }
  ParamSet(ParamSet&&) noexcept = default;
  ParamSet& operator=(ParamSet&&) noexcept = default;

  void visit(ParamVisitor& visitor) { held_->visit(visitor); }
  // The struct; throws std::logic_error if it is not a P.
  template <class P>
  [[nodiscard]] const P& get() const {
    return const_cast<ParamSet*>(this)->get<P>();
  }
  template <class P>
  [[nodiscard]] P& get() {
    auto* held = dynamic_cast<Held<P>*>(held_.get());
    if (held == nullptr) throw std::logic_error(std::string("ParamSet does not hold ") + typeid(P).name());
    return held->params;
  }

 private:
  struct Base {
    virtual ~Base() = default;
    [[nodiscard]] virtual std::unique_ptr<Base> clone() const = 0;
    virtual void visit(ParamVisitor& visitor) = 0;
  };
  template <class P>
  struct Held final : Base {
    explicit Held(P p) : params(std::move(p)) {}
    [[nodiscard]] std::unique_ptr<Base> clone() const override { return std::make_unique<Held>(params); }
    void visit(ParamVisitor& visitor) override { describe_params(params, visitor); }
    P params;
  };
  std::unique_ptr<Base> held_;
};

}  // namespace cartpole
