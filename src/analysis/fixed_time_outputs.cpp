#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cartpole/analysis/compare_set.h"
#include "cartpole/analysis/fixed_time_study.h"
#include "cartpole/analysis/plot.h"
#include "cartpole/analysis/statistics.h"
#include "cartpole/analysis/sweep_spec.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/number_format.h"
#include "cartpole/sim/metric_table.h"

namespace cartpole::analysis {

namespace {

// Per box and controller.
struct BoxSummary {
  std::size_t runs = 0, ok = 0, diverged = 0, never_settled = 0;
  double worst_capped = 0.0;  // worst settling time, never/diverged = duration [s]
  std::optional<double> median_settling;
  double worst_e1 = 0.0, worst_e2 = 0.0;  // where the worst happened
  std::optional<double> worst_s_time;     // over runs whose |s| entered the band
  std::optional<double> worst_ideal_s_time;
  double max_abs_u = 0.0;
  [[nodiscard]] bool all_settled() const { return ok == runs && never_settled == 0; }
};

BoxSummary summarize(const FixedTimeStudy& st, std::size_t box, const std::string& controller) {
  BoxSummary b;
  std::vector<double> settled;
  bool first = true;
  for (const FixedTimeRun& r : st.runs) {
    if (r.box != box || r.controller != controller) continue;
    ++b.runs;
    if (r.status == "ok") ++b.ok; else ++b.diverged;
    if (r.status == "ok" && !r.settling_time) ++b.never_settled;
    const double capped = r.settling_time ? *r.settling_time : st.base.sim.duration;
    if (r.settling_time) settled.push_back(*r.settling_time);
    if (first || capped > b.worst_capped) {
      b.worst_capped = capped;
      b.worst_e1 = r.e1_0;
      b.worst_e2 = r.e2_0;
    }
    first = false;
    if (r.s_time) b.worst_s_time = std::max(b.worst_s_time.value_or(0.0), *r.s_time);
    if (r.ideal_s_time) b.worst_ideal_s_time = std::max(b.worst_ideal_s_time.value_or(0.0), *r.ideal_s_time);
    b.max_abs_u = std::max(b.max_abs_u, r.max_abs_u);
  }
  if (!settled.empty()) b.median_settling = median(settled);
  return b;
}

std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string num(const std::optional<double>& v) { return v ? num(*v) : std::string("—"); }

nlohmann::ordered_json opt(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

std::string csv_text(const FixedTimeStudy& st) {
  std::string csv = std::string("box,box_theta,box_theta_dot,controller,e1_0,e2_0,status,") +
                    metric_key(MetricId::kSettlingTime) + ",s_time,ideal_s_time," + metric_key(MetricId::kMaxAbsU) +
                    ",stopped_at\n";
  const auto field = [](const std::optional<double>& v) { return v ? format_number(*v) : std::string(); };
  for (const FixedTimeRun& r : st.runs) {
    const Box& b = st.boxes[r.box];
    csv += std::to_string(r.box) + "," + format_number(b.theta) + "," + format_number(b.theta_dot) + "," +
           r.controller + "," + format_number(r.e1_0) + "," + format_number(r.e2_0) + "," + r.status + "," +
           field(r.settling_time) + "," + field(r.s_time) + "," + field(r.ideal_s_time) + "," +
           format_number(r.max_abs_u) + "," + field(r.stopped_at) + "\n";
  }
  return csv;
}

nlohmann::ordered_json bound_json(const FixedTimeStudy& st) {
  const AftsmcDoParams& g = st.base.controller_params("aftsmc-do").get<AftsmcDoParams>();
  const FixedTimeBound& b = st.bound;
  return {{"gains", {{"alpha1", g.alpha1}, {"alpha2", g.alpha2}, {"p", g.p}, {"q", g.q}, {"k1", g.k1},
                     {"k2", g.k2}, {"gamma1", g.gamma1}, {"gamma2", g.gamma2}}},
          {"reach_standard", b.reach_standard},
          {"reach_sup", b.reach_sup},
          {"settle_band", b.band},
          {"band_time", b.band_time},
          {"total_standard", b.total_standard},
          {"total_sup", b.total_sup},
          {"tail_rate", b.tail_rate},
          {"formulae",
           {{"reach_standard", "1/(k1 (1-gamma1)) + 1/(k2 (gamma2-1))"},
            {"reach_sup", "int_0^inf ds / (k1 s^gamma1 + k2 s^gamma2)"},
            {"band_time", "int_band^inf de / (alpha1 e + alpha2 e^(p/q)): entry into |e1| <= band on s = 0"},
            {"total", "reach + band_time: the settling-time bound of the ideal loop, any initial condition"},
            {"tail_rate", "alpha1: on s = 0, |e1| ~ exp(-alpha1 t) near 0 (asymptotic, not finite-time)"}}}};
}

nlohmann::ordered_json study_json(const FixedTimeStudy& st) {
  nlohmann::ordered_json j;
  if (st.interrupted) j["status"] = "interrupted";
  j["scenario"] = st.options.scenario_path;
  j["overrides"] = st.options.overrides;
  j["plant"] = st.base.plant.name;
  j["nominal_model"] = std::string(to_string(st.base.nominal.kind));
  j["controllers"] = st.controllers;
  j["points_per_axis"] = st.options.points;
  j["s_band"] = st.options.s_band;
  j["duration"] = st.base.sim.duration;
  j["bound"] = bound_json(st);
  j["boxes"] = nlohmann::ordered_json::array();
  for (std::size_t b = 0; b < st.boxes.size(); ++b) {
    nlohmann::ordered_json box = {{"theta", st.boxes[b].theta}, {"theta_dot", st.boxes[b].theta_dot}};
    for (const std::string& c : st.controllers) {
      const BoxSummary s = summarize(st, b, c);
      box["controllers"][c] = {{"runs", s.runs},
                               {"ok", s.ok},
                               {"diverged", s.diverged},
                               {"never_settled", s.never_settled},
                               {"all_settled", s.all_settled()},
                               {"worst_settling_time", s.worst_capped},
                               {"worst_at", {{"e1_0", s.worst_e1}, {"e2_0", s.worst_e2}}},
                               {"median_settling_time", opt(s.median_settling)},
                               {"worst_s_time", opt(s.worst_s_time)},
                               {"worst_ideal_s_time", opt(s.worst_ideal_s_time)},
                               {metric_key(MetricId::kMaxAbsU), s.max_abs_u}};
    }
    j["boxes"].push_back(box);
  }
  return j;
}

std::string box_label(const Box& b) { return "±" + num(b.theta) + " rad / ±" + num(b.theta_dot) + " rad/s"; }

Figure plot_figure(const FixedTimeStudy& st, std::string& data) {
  data = "box,label";
  for (const std::string& c : st.controllers) data += ",worst_settling_" + c + ",worst_s_time_" + c;
  data += "\n";
  for (std::size_t b = 0; b < st.boxes.size(); ++b) {
    data += std::to_string(b) + "," + box_label(st.boxes[b]);
    for (const std::string& c : st.controllers) {
      const BoxSummary s = summarize(st, b, c);
      data += ',';
      data += format_number(s.worst_capped);
      data += ',';
      data += s.worst_s_time ? format_number(*s.worst_s_time) : std::string("NaN");
    }
    data += "\n";
  }
  Figure f;
  f.name = "fixed_time";
  f.width = 1200;
  f.title = "Worst settling time against the size of the initial-condition box, " +
            plant_label(st.base.plant.name);
  PlotPanel p;
  p.xlabel = "box of initial errors |e_1(0)| ≤ Θ [rad], |e_2(0)| ≤ Ω [rad/s]";
  p.ylabel = "time [s]";
  p.settings = {"set xrange [-0.3:" + format_number(static_cast<double>(st.boxes.size()) - 0.7) + "]",
                "set yrange [0:*]", "set xtics rotate by -20"};
  for (std::size_t c = 0; c < st.controllers.size(); ++c) {
    const std::string col = controller_colour(st.controllers[c], c);
    const int settle_col = 3 + 2 * static_cast<int>(c);
    p.series.push_back({"fixed_time_plot.csv", "1:" + std::to_string(settle_col) + ":xtic(2)",
                        controller_label(st.controllers[c]) + " worst settling",
                        "linespoints lw 2 pt 7 ps 1.2 lc rgb '" + col + "'"});
    // AFOTVSMC's surface (3) starts at s = 0 by design: its |s| time says nothing.
    if (st.controllers[c] != "aftsmc-do") continue;
    p.series.push_back({"fixed_time_plot.csv", "1:" + std::to_string(settle_col + 1),
                        controller_label(st.controllers[c]) + " worst |s| ≤ " + num(st.options.s_band),
                        "linespoints lw 1.5 dt 2 pt 6 ps 1.0 lc rgb '" + col + "'"});
  }
  p.series.push_back({"fixed_time_plot.csv", "1:(" + format_number(st.bound.total_sup) + ")",
                      "bound sup T_s + T_e = " + num(st.bound.total_sup) + " s", "lines lw 2 lc rgb '#000000'"});
  p.series.push_back({"fixed_time_plot.csv", "1:(" + format_number(st.bound.total_standard) + ")",
                      "standard bound = " + num(st.bound.total_standard) + " s", "lines lw 1.5 dt 2 lc rgb '#000000'"});
  p.series.push_back({"fixed_time_plot.csv", "1:(" + format_number(st.bound.reach_sup) + ")",
                      "reaching, sup T_s = " + num(st.bound.reach_sup) + " s", "lines lw 1.5 dt 3 lc rgb '#777777'"});
  f.panels.push_back(p);
  return f;
}

std::string markdown(const FixedTimeStudy& st, bool drawn) {
  const AftsmcDoParams& g = st.base.controller_params("aftsmc-do").get<AftsmcDoParams>();
  const FixedTimeBound& b = st.bound;
  std::ostringstream md;
  md << "# Fixed-time check: " << st.options.scenario_path << " on the "
     << plant_label(st.base.plant.name) << "\n\n";
  md << "Nominal model `" << to_string(st.base.nominal.kind) << "`; overrides:";
  if (st.options.overrides.empty()) md << " none";
  for (const std::string& o : st.options.overrides) md << " `" << o << "`";
  md << ". Each box runs a " << st.options.points << " x " << st.options.points
     << " grid of initial errors (e1(0), e2(0)) spanning |e1(0)| <= Θ, |e2(0)| <= Ω, boundary and corners included; "
     << "runs last " << num(st.base.sim.duration) << " s; settle band |e1| < " << num(b.band) << " rad; |s| band "
     << num(st.options.s_band) << " rad/s.\n\n";

  md << "## The bound (fixed_time_bound.h)\n\n"
     << "AFTSMC-DO gains: alpha1 = " << num(g.alpha1) << ", alpha2 = " << num(g.alpha2) << ", p/q = " << num(g.p)
     << "/" << num(g.q) << ", k1 = " << num(g.k1) << ", k2 = " << num(g.k2) << ", gamma1 = " << num(g.gamma1)
     << ", gamma2 = " << num(g.gamma2) << ".\n\n"
     << "1. Reaching, on sigma = 0: s_dot = -k1 sig^gamma1(s) - k2 sig^gamma2(s). With V = |s|, the time from any s(0) "
        "to 0 is at most sup T_s = ∫_0^∞ ds/(k1 s^gamma1 + k2 s^gamma2) = **"
     << num(b.reach_sup) << " s**, itself below the standard bound 1/(k1(1-gamma1)) + 1/(k2(gamma2-1)) = "
     << num(1.0 / (g.k1 * (1 - g.gamma1))) << " + " << num(1.0 / (g.k2 * (g.gamma2 - 1))) << " = "
     << num(b.reach_standard) << " s. This part is fixed-time.\n"
     << "2. Sliding, on s = 0: e1_dot = -alpha1 e1 - alpha2 sig^{p/q}(e1) with p/q = " << num(g.p / g.q)
     << " > 1. Both exponents are >= 1, so near 0 the linear term dominates and |e1| ~ exp(-" << num(g.alpha1)
     << " t): e1 converges exponentially, it does not reach 0 in finite time, let alone in fixed time. Because p/q > 1 "
        "the time to enter the band |e1| <= eps from ANY e1 is bounded: T_e(eps) = ∫_eps^∞ de/(alpha1 e + alpha2 "
        "e^{p/q}) = **"
     << num(b.band_time) << " s** for eps = " << num(b.band) << " rad; it grows like ln(1/eps)/alpha1 as eps -> 0.\n"
     << "3. So the ideal loop settles into the band within sup T_s + T_e = **" << num(b.total_sup)
     << " s** (standard form " << num(b.total_standard) << " s) from every initial condition: practical fixed-time "
        "convergence to the band. The paper's Theorem 1 (e1, e2 -> 0 in fixed time) does not follow from (17) with "
        "p/q > 1 (an exponent below 1 is needed), and its proof (26)-(31) shows only V_dot < 0. The observer error "
        "enters as s_dot = ... + sigma with |sigma| <= |Delta - Delta_hat|, and the plant's b(x) is regularised near "
        "|theta| = pi/2, so measured times may exceed the ideal bound.\n\n";

  md << "## Measured\n\n| box Θ [rad] | Ω [rad/s] | controller | runs | ok | settled | worst settling [s] | at (e1, e2) "
        "| median [s] | worst \\|s\\| time [s] | ideal \\|s\\| time (max) [s] | max \\|u\\| [N] |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < st.boxes.size(); ++i) {
    for (const std::string& c : st.controllers) {
      const BoxSummary s = summarize(st, i, c);
      md << "| " << num(st.boxes[i].theta) << " | " << num(st.boxes[i].theta_dot) << " | " << controller_label(c)
         << " | " << s.runs << " | " << s.ok << " | " << (s.runs - s.diverged - s.never_settled) << " | "
         << (s.all_settled() ? num(s.worst_capped) : ">= " + num(s.worst_capped) + " (not all settled)") << " | ("
         << num(s.worst_e1) << ", " << num(s.worst_e2) << ") | " << num(s.median_settling) << " | "
         << num(s.worst_s_time) << " | " << num(s.worst_ideal_s_time) << " | " << num(s.max_abs_u) << " |\n";
    }
  }
  md << "\n'worst |s| time': the latest time after which |s| stayed within the |s| band; 'ideal |s| time' is "
        "T_s(s(0)) - T_s(s_band) of the ideal reaching law for the run's s(0) under AFTSMC-DO's surface (17). "
        "AFOTVSMC's surface (3) is another s that starts at 0 by design (lambda(0) = -e(0)): its |s| time says how "
        "long it took to stay near 0, not how long a reaching phase took.\n\n";
  if (drawn) md << "![worst settling time against box size](fixed_time.png)\n\n";

  md << "## Verdict\n\n";
  for (const std::string& c : st.controllers) {
    double worst = 0.0;
    std::size_t worst_box = 0;
    bool all = true;
    for (std::size_t i = 0; i < st.boxes.size(); ++i) {
      const BoxSummary s = summarize(st, i, c);
      all = all && s.all_settled();
      if (s.worst_capped > worst) {
        worst = s.worst_capped;
        worst_box = i;
      }
    }
    const BoxSummary first = summarize(st, 0, c), last = summarize(st, st.boxes.size() - 1, c);
    md << "- " << controller_label(c) << ": " << (all ? "every run settled" : "NOT every run settled")
       << "; worst settling time " << num(worst) << " s (box " << box_label(st.boxes[worst_box]) << ")";
    if (c == "aftsmc-do") {
      md << (all && worst <= b.total_sup ? ", within" : ", beyond") << " the bound " << num(b.total_sup) << " s";
    }
    md << ". From the smallest box to the largest (Θ x" << num(st.boxes.back().theta / st.boxes.front().theta)
       << ", Ω x" << num(st.boxes.back().theta_dot / st.boxes.front().theta_dot) << ") the worst settling time goes "
       << num(first.worst_capped) << " -> " << num(last.worst_capped) << " s (x"
       << num(last.worst_capped / std::max(first.worst_capped, 1e-12)) << ").\n";
  }
  md << "\nA bounded worst settling time over growing boxes is the signature of (practical) fixed-time convergence "
        "to the band; the exponential tail inside it (rate alpha1 = "
     << num(g.alpha1) << " /s) is what (17) actually delivers near e1 = 0.\n";
  return md.str();
}

}  // namespace

bool write_fixed_time_outputs(const std::string& dir, const FixedTimeStudy& st) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir + "/fixed_time.csv", csv_text(st));
  write_file_atomically(dir + "/fixed_time.json", study_json(st).dump(2) + "\n");
  std::string data;
  const Figure figure = plot_figure(st, data);
  write_file_atomically(dir + "/fixed_time_plot.csv", data);
  const Gnuplot gnuplot;
  const DrawResult drawn = gnuplot.draw(dir, figure);
  write_file_atomically(dir + "/fixed_time.md", markdown(st, drawn.rendered));
  return drawn.rendered;
}

}  // namespace cartpole::analysis
