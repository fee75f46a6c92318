#include "cartpole/sim/reference.h"

#include <cmath>

namespace cartpole {

namespace {

class PaperReference final : public Reference {
 public:
  [[nodiscard]] ReferenceSample evaluate(double t) const override {
    // (34) and its derivatives.
    const double e1 = std::exp(-t);
    const double e4 = std::exp(-4.0 * t);
    return {1.0 + e1 - 0.25 * e4, -e1 + e4, e1 - 4.0 * e4};
  }
};

class ConstantReference final : public Reference {
 public:
  explicit ConstantReference(const ConstantReferenceParams& p) : p_(p) {}
  [[nodiscard]] ReferenceSample evaluate(double) const override { return {p_.value, 0.0, 0.0}; }

 private:
  ConstantReferenceParams p_;
};

class StepReference final : public Reference {
 public:
  explicit StepReference(const StepReferenceParams& p) : p_(p) {}
  [[nodiscard]] ReferenceSample evaluate(double t) const override {
    return {t < p_.step_time ? p_.before : p_.after, 0.0, 0.0};
  }

 private:
  StepReferenceParams p_;
};

class SineReference final : public Reference {
 public:
  explicit SineReference(const SineReferenceParams& p) : p_(p) {}
  [[nodiscard]] ReferenceSample evaluate(double t) const override {
    const double w = p_.omega;
    return {p_.offset + p_.amplitude * std::sin(w * t), p_.amplitude * w * std::cos(w * t),
            -p_.amplitude * w * w * std::sin(w * t)};
  }

 private:
  SineReferenceParams p_;
};

}  // namespace

void describe_params(ConstantReferenceParams& p, ParamVisitor& v) {
  v.real("value", p.value, kAnyReal, "rad");
}

void describe_params(StepReferenceParams& p, ParamVisitor& v) {
  v.real("before", p.before, kAnyReal, "rad");
  v.real("after", p.after, kAnyReal, "rad");
  v.real("step_time", p.step_time, kNonNegative, "s");
}

void describe_params(SineReferenceParams& p, ParamVisitor& v) {
  v.real("offset", p.offset, kAnyReal, "rad");
  v.real("amplitude", p.amplitude, kAnyReal, "rad");
  v.real("omega", p.omega, kNonNegative, "rad/s");
}

ReferenceEntry paper_reference_entry() {
  return {"paper", "the paper's x_d = 1 + e^-t - 0.25 e^-4t, eq. (34)", "theta_d (34)", ParamSet{},
          [](const ParamSet&) -> std::unique_ptr<Reference> { return std::make_unique<PaperReference>(); }};
}

ReferenceEntry constant_reference_entry() {
  return {"constant", "x_d = value (regulation)", "theta_d", ParamSet(ConstantReferenceParams{}),
          [](const ParamSet& p) -> std::unique_ptr<Reference> {
            return std::make_unique<ConstantReference>(p.get<ConstantReferenceParams>());
          }};
}

ReferenceEntry step_reference_entry() {
  return {"step", "x_d = before, then after from step_time on", "theta_d", ParamSet(StepReferenceParams{}),
          [](const ParamSet& p) -> std::unique_ptr<Reference> {
            return std::make_unique<StepReference>(p.get<StepReferenceParams>());
          }};
}

ReferenceEntry sine_reference_entry() {
  return {"sine", "x_d = offset + amplitude sin(omega t)", "theta_d", ParamSet(SineReferenceParams{}),
          [](const ParamSet& p) -> std::unique_ptr<Reference> {
            return std::make_unique<SineReference>(p.get<SineReferenceParams>());
          }};
}

}  // namespace cartpole
