#include "cartpole/sim/metric_table.h"

#include <cmath>

namespace cartpole {

namespace {

// A tail metric is NaN when the run stopped before the tail: no value. The
// integrals and the effort metrics always have one (NaN only if the state
// was not finite, which summary.json writes as null all the same).
std::optional<double> number(double v) { return std::isnan(v) ? std::nullopt : std::optional<double>(v); }

// Ordered as MetricId: metric_info(id) indexes it.
constexpr MetricInfo kMetrics[] = {
    {MetricId::kIae, "iae", "rad s", "integral of |e1|, e1 = theta - theta_ref wrapped to (-pi, pi]", true, "sum |e1| T",
     "every run, over the horizon it covers", [](const Metrics& m) { return std::optional<double>(m.iae); }},
    {MetricId::kIse, "ise", "rad^2 s", "integral of e1^2", true, "sum e1^2 T",
     "every run, over the horizon it covers", [](const Metrics& m) { return std::optional<double>(m.ise); }},
    {MetricId::kItae, "itae", "rad s^2", "time-weighted integral of |e1|", true, "sum t |e1| T",
     "every run, over the horizon it covers", [](const Metrics& m) { return std::optional<double>(m.itae); }},
    {MetricId::kSettlingTime, "settling_time", "s", "when |e1| entered the settle band for good", true,
     "the first time after which |e1| < metrics.settle_band", "runs that settle; null when |e1| never stays in the band",
     [](const Metrics& m) { return m.settling_time; }},
    {MetricId::kRmsE1Tail, "rms_e1_tail", "rad", "steady-state error: RMS of e1 over the tail", true,
     "sqrt(mean e1^2) over t >= duration / 2", "runs that reach the tail",
     [](const Metrics& m) { return number(m.rms_e1_tail); }},
    {MetricId::kMaxAbsE1Tail, "max_abs_e1_tail", "rad", "largest |e1| over the tail", true,
     "max |e1| over t >= duration / 2", "runs that reach the tail",
     [](const Metrics& m) { return number(m.max_abs_e1_tail); }},
    {MetricId::kMaxAbsU, "max_abs_u", "N", "peak control effort", true, "max |u| over finite u", "every run",
     [](const Metrics& m) { return std::optional<double>(m.max_abs_u); }},
    {MetricId::kUEnergy, "u_energy", "N^2 s", "control energy", true, "sum u^2 T over finite u", "every run",
     [](const Metrics& m) { return std::optional<double>(m.u_energy); }},
    {MetricId::kUTotalVariation, "u_total_variation", "N", "chattering: how much u moves", true,
     "sum |u_k - u_k-1| over finite u", "every run", [](const Metrics& m) { return std::optional<double>(m.u_total_variation); }},
    {MetricId::kDeltaRmsError, "delta_rms_error", "rad/s^2", "disturbance estimation error against Delta (33)",
     true, "RMS of Delta - delta_hat over t >= 1 s", "controllers exporting a delta_hat signal",
     [](const Metrics& m) { return m.delta_rms_error; }},
    {MetricId::kLumpedDeltaRmsError, "lumped_delta_rms_error", "rad/s^2",
     "estimation error against the lumped uncertainty the observer faces (model error included)", true,
     "RMS of delta_lumped - delta_hat over t >= 1 s", "controllers exporting delta_hat, plants giving delta_lumped",
     [](const Metrics& m) { return m.lumped_delta_rms_error; }},
    {MetricId::kMaxAbsX, "max_abs_x", "m", "how far the cart went from the track centre", true, "max |x|",
     "plants with a cart", [](const Metrics& m) { return m.max_abs_x; }},
    {MetricId::kFinalAbsX, "final_abs_x", "m", "where the cart ended up", true, "|x| at the last sample",
     "plants with a cart", [](const Metrics& m) { return m.final_abs_x; }},
    {MetricId::kTrackMargin, "track_margin", "m", "track left at the cart's farthest point", false,
     "track.half_length - max |x| (< 0 into a bumper)", "plants with a cart on a finite track",
     [](const Metrics& m) { return m.track_margin; }},
    {MetricId::kEndStopImpacts, "end_stop_impacts", "1", "hits on the track's end stops", true,
     "the plant's count of impacts at its end stops", "plants with end stops (track.end_stop = bumper)",
     [](const Metrics& m) { return m.end_stop_impacts; }},
    {MetricId::kMaxImpactSpeed, "max_impact_speed", "m/s", "hardest hit on an end stop", true,
     "largest cart speed into an end stop, 0 without impacts", "plants with end stops (track.end_stop = bumper)",
     [](const Metrics& m) { return m.max_impact_speed; }},
    {MetricId::kTimeToFall, "time_to_fall", "s", "when the pole was lost", false,
     "the first sample with |e1| >= pi/2", "task.kind track or balance, runs whose pole fell; null when it never did",
     [](const Metrics& m) { return m.time_to_fall; }},
    {MetricId::kUprightFraction, "upright_fraction", "1", "share of the run with the pole above the horizontal",
     false, "sum T over |wrap(theta)| < pi/2, over the horizon", "runs of more than one sample",
     [](const Metrics& m) { return m.upright_fraction; }},
};

constexpr bool ordered_as_ids() {
  for (std::size_t i = 0; i < std::size(kMetrics); ++i) {
    if (static_cast<std::size_t>(kMetrics[i].id) != i) return false;
  }
  return true;
}
static_assert(ordered_as_ids(), "kMetrics must list the metrics in MetricId order");

}  // namespace

std::span<const MetricInfo> metric_table() { return kMetrics; }

const MetricInfo& metric_info(MetricId id) { return kMetrics[static_cast<std::size_t>(id)]; }

const MetricInfo* find_metric(std::string_view key) {
  for (const MetricInfo& m : kMetrics) {
    if (key == m.key) return &m;
  }
  return nullptr;
}

RecordedMetrics::RecordedMetrics() : values_(std::size(kMetrics)) {}

RecordedMetrics::RecordedMetrics(const Metrics& metrics) : RecordedMetrics() {
  for (const MetricInfo& m : kMetrics) set(m.id, m.value(metrics));
}

void RecordedMetrics::set(MetricId id, std::optional<double> value) {
  values_[static_cast<std::size_t>(id)] = value && std::isfinite(*value) ? value : std::nullopt;
}

}  // namespace cartpole
