// `seastrip barge`: the seed report's closed-form heave and roll of a box barge
// (lib/seastrip/barge), for one barge or swept over one parameter.
#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "seastrip/barge/barge.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/geometry/parametric.hpp"
#include "seastrip/geometry/slicer.hpp"
#include "seastrip/io/staged_files.hpp"
#include "seastrip/presentation/barge.hpp"
#include "seastrip/workflow/barge.hpp"
#include "seastrip/workflow/prepared_case.hpp"
#include "seastrip/presentation/svg.hpp"
#include "seastrip/presentation/text_table.hpp"
#include "seastrip/motion/seakeeping.hpp"
#include "seastrip/section/half_circle.hpp"
#include "seastrip/section/lewis.hpp"
#include "seastrip/wave/dispersion.hpp"

namespace seastrip::cli {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = std::numbers::pi / 180.0;

enum class CaOption { seed, image, none };

struct BargeCommandOptions {
  double length = kNan;
  double breadth = kNan;
  double draft = kNan;
  double kg = kNan;
  double roll_gyration = kNan;  // NaN: 0.35 B
  double depth = kNan;
  double wave_height = kNan;
  double wave_period = kNan;
  double heading_deg = kNan;    // NaN: heave at 180 deg, roll at 90 deg
  double speed = 0.0;
  double damping_ratio = kNan;  // both, if given
  double heave_damping_ratio = 0.10;
  bool heave_radiated_damping = false;
  double roll_damping_ratio = 0.05;
  CaOption ca = CaOption::seed;
  double roll_added_coefficient = kNan;
  bool roll_added_lewis = false;
  double roll_added_inertia = kNan;
  double rho = 1025.0;
  double g = 9.81;
  std::string sweep;
  bool compare = false;
  std::string plot;
  std::string case_path;  // a case file with a box hull, instead of the dimensions
  OutputOptions output;
};

// The parameters `--sweep` can vary.
const std::vector<std::string>& sweep_names() {
  static const std::vector<std::string> names{"length", "breadth", "draft", "kg",
                                              "roll-gyration", "wave-period", "wave-height",
                                              "heading", "speed"};
  return names;
}

struct Sweep {
  std::string name;
  std::vector<double> values;
};

Sweep parse_sweep(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return InputError("command line", "--sweep", fmt::format("'{}': {} (expected NAME=FROM:TO:N)", text, why));
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw bad("no '='");
  Sweep s;
  s.name = text.substr(0, eq);
  bool known = false;
  for (const auto& n : sweep_names()) known = known || n == s.name;
  if (!known) throw bad("unknown parameter '" + s.name + "'");
  std::vector<std::string> parts;
  std::stringstream ss(text.substr(eq + 1));
  for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
  if (parts.size() != 3) throw bad("need FROM:TO:N");
  double from = 0, to = 0;
  long n = 0;
  try {
    std::size_t used = 0;
    from = std::stod(parts[0], &used);
    if (used != parts[0].size()) throw bad("FROM is not a number");
    to = std::stod(parts[1], &used);
    if (used != parts[1].size()) throw bad("TO is not a number");
    n = std::stol(parts[2], &used);
    if (used != parts[2].size()) throw bad("N is not an integer");
  } catch (const std::logic_error&) {
    throw bad("not a number");
  }
  if (n < 1 || n > 100000) throw bad("N must be between 1 and 100000");
  for (long i = 0; i < n; ++i)
    s.values.push_back(n == 1 ? from : from + (to - from) * static_cast<double>(i) / static_cast<double>(n - 1));
  return s;
}

void set_parameter(BargeCommandOptions& o, const std::string& name, double v) {
  if (name == "length") o.length = v;
  else if (name == "breadth") o.breadth = v;
  else if (name == "draft") o.draft = v;
  else if (name == "kg") o.kg = v;
  else if (name == "roll-gyration") o.roll_gyration = v;
  else if (name == "wave-period") o.wave_period = v;
  else if (name == "wave-height") o.wave_height = v;
  else if (name == "heading") o.heading_deg = v;
  else if (name == "speed") o.speed = v;
}

void require(double v, const char* option, bool positive = true) {
  if (std::isnan(v)) throw InputError("command line", option, "is required");
  if (positive && !(v > 0.0)) throw InputError("command line", option, fmt::format("must be positive, got {}", v));
}

HeaveAddedMassModel ca_model(CaOption c) {
  switch (c) {
    case CaOption::seed: return HeaveAddedMassModel::dnv_seed;
    case CaOption::image: return HeaveAddedMassModel::dnv_image;
    case CaOption::none: return HeaveAddedMassModel::half_circle;
  }
  return HeaveAddedMassModel::dnv_seed;
}

struct Evaluation {
  nlohmann::json json;
  std::vector<std::string> warnings;
};

nlohmann::json response_json(const DofResponse& r, double heading_deg, double wave_omega) {
  return {{"heading_deg", heading_deg},
          {"wave_frequency", wave_omega},
          {"encounter_frequency", r.encounter_frequency},
          {"force_amplitude", std::abs(r.force)},
          {"force_phase", std::arg(r.force)},
          {"damping", r.damping},
          {"damping_ratio", r.damping_ratio},
          {"frequency_ratio", r.frequency_ratio},
          {"daf", r.daf},
          {"amplitude", r.amplitude},
          {"phase", r.phase},
          {"phase_lag", r.phase_lag}};
}

nlohmann::json validity_json(const Validity& v) {
  return {{"wavelength", v.wavelength},
          {"characteristic_dimension", v.characteristic_dimension},
          {"long_wave", v.long_wave},
          {"deep_water", v.deep_water},
          {"wave_not_breaking", v.wave_not_breaking},
          {"encounter_positive", v.encounter_positive},
          {"roll_stable", v.roll_stable},
          {"small_heave", v.small_heave},
          {"small_roll", v.small_roll},
          {"heave_limit", v.heave_limit},
          {"roll_limit", v.roll_limit},
          {"ok", v.ok()}};
}

Evaluation evaluate(const BargeCommandOptions& o) {
  require(o.length, "--length");
  require(o.breadth, "--breadth");
  require(o.draft, "--draft");
  require(o.kg, "--kg", false);
  BargeParticulars p;
  p.length = o.length;
  p.breadth = o.breadth;
  p.draft = o.draft;
  p.kg = o.kg;
  p.roll_gyration = std::isnan(o.roll_gyration) ? 0.35 * o.breadth : o.roll_gyration;
  p.depth = o.depth;
  BargeOptions bo;
  bo.heave_added_mass = ca_model(o.ca);
  if (!std::isnan(o.roll_added_coefficient))
    bo.roll_added_inertia = RollAddedInertia::from_coefficient(o.roll_added_coefficient);
  else if (o.roll_added_lewis) {
    // The Lewis form of the rectangle (sigma = 1) at infinite frequency, the
    // closed form of lewis.hpp: roll about the waterline point and the sway
    // coupling, moved to G by the barge module. The frequency-free limit suits
    // a model whose other added mass (heave, C_A) is frequency free too.
    Environment env0;
    env0.rho = o.rho;
    env0.g = o.g;
    const SectionCoefficients c = lewis_infinite_frequency(fit_lewis_form(o.breadth, o.draft, 1.0), env0);
    bo.roll_added_inertia = RollAddedInertia::from_section(c.a44, c.a24, c.a22);
  }
  else if (!std::isnan(o.roll_added_inertia))
    bo.roll_added_inertia = RollAddedInertia::from_total(o.roll_added_inertia);
  Environment env;
  env.rho = o.rho;
  env.g = o.g;
  const Barge barge(p, bo, env);

  Evaluation out;
  out.warnings = barge.warnings();
  const auto& ca = barge.heave_added_mass_coefficient();
  const double ca_seed = heave_added_mass_coefficient(HeaveAddedMassModel::dnv_seed, p.breadth, p.draft).value;
  const double ca_image = heave_added_mass_coefficient(HeaveAddedMassModel::dnv_image, p.breadth, p.draft).value;
  nlohmann::json& j = out.json;
  j["particulars"] = {{"length", p.length}, {"breadth", p.breadth}, {"draft", p.draft},
                      {"kg", p.kg}, {"roll_gyration", p.roll_gyration}, {"rho", env.rho}, {"g", env.g}};
  j["hydrostatics"] = {{"volume", barge.displaced_volume()}, {"kb", barge.kb()},
                       {"bm", barge.bm()}, {"gm", barge.gm()}};
  j["heave"] = {{"mass", barge.mass()},
                {"added_mass", barge.heave_added_mass()},
                {"added_mass_model", std::string(to_string(bo.heave_added_mass))},
                {"added_mass_coefficient", ca.value},
                // The two readings of DNV-RP-H103 Table A-1 side by side (added_mass.hpp).
                {"added_mass_coefficient_seed", ca_seed},
                {"added_mass_coefficient_image", ca_image},
                {"stiffness", barge.heave_stiffness()},
                {"natural_period", barge.heave_natural_period()}};
  const double roll_period = barge.roll_natural_period();
  j["roll"] = {{"inertia", barge.roll_inertia()},
               {"added_mass", barge.roll_added_inertia()},  // added inertia [kg m^2], key per DESIGN.md
               {"stiffness", barge.roll_stiffness()},
               {"natural_period", std::isnan(roll_period) ? nlohmann::json(nullptr) : nlohmann::json(roll_period)}};

  if (!std::isnan(o.wave_period)) {
    require(o.wave_period, "--wave-period");
    const double height = std::isnan(o.wave_height) ? 2.0 : o.wave_height;
    if (!(height >= 0.0)) throw InputError("command line", "--wave-height", "must be >= 0");
    RegularWave w;
    w.amplitude = 0.5 * height;
    w.omega = 2.0 * std::numbers::pi / o.wave_period;
    w.speed = o.speed;
    // Without --heading each motion gets the seed's wave: heave with waves along
    // the length (seed §3.5.5, here head seas), roll in beam seas (seed §3.6.5).
    const double heave_heading = std::isnan(o.heading_deg) ? 180.0 : o.heading_deg;
    const double roll_heading = std::isnan(o.heading_deg) ? 90.0 : o.heading_deg;
    DampingSpec heave_d = DampingSpec::ratio(std::isnan(o.damping_ratio) ? o.heave_damping_ratio : o.damping_ratio);
    if (o.heave_radiated_damping) {
      // Seed eq. 3.39 with the radiated-wave ratio of Ursell's heaving
      // semicircle of diameter B at the encounter frequency (the seed leaves the
      // ratio to a forced-oscillation test; the half circle is its added-mass model).
      const double we = std::abs(encounter_frequency(w.omega, o.speed, heave_heading * kDeg, env));
      heave_d = DampingSpec::radiated_wave(solve_ursell_tasai(semicircle_form(0.5 * o.breadth), we, env).heave_wave_ratio);
    }
    const DampingSpec roll_d = DampingSpec::ratio(std::isnan(o.damping_ratio) ? o.roll_damping_ratio : o.damping_ratio);
    w.heading = heave_heading * kDeg;
    const BargeResponse rh = barge.respond(w, heave_d, roll_d);
    BargeResponse rr = rh;
    if (roll_heading != heave_heading) {
      w.heading = roll_heading * kDeg;
      rr = barge.respond(w, heave_d, roll_d);
    }
    j["wave"] = {{"height", height}, {"period", o.wave_period}, {"frequency", w.omega}, {"speed", o.speed}};
    j["heave"].update(response_json(rh.heave, heave_heading, w.omega));
    j["roll"].update(response_json(rr.roll, roll_heading, w.omega));
    j["heave"]["validity"] = validity_json(rh.validity);
    j["roll"]["validity"] = validity_json(rr.validity);
    for (const std::vector<std::string>* ws : std::array<const std::vector<std::string>*, 2>{&rh.validity.warnings, &rr.validity.warnings})
      for (const auto& w_text : *ws)
        if (std::find(out.warnings.begin(), out.warnings.end(), w_text) == out.warnings.end())
          out.warnings.push_back(w_text);
  }
  j["warnings"] = out.warnings;
  return out;
}

std::string fmt_or_dash(const nlohmann::json& v, const char* f, double scale = 1.0) {
  if (v.is_null() || !v.is_number()) return "-";
  const double x = v.get<double>() * scale;
  if (std::isnan(x)) return "-";
  return fmt::format(fmt::runtime(f), x);
}

std::string single_text(const nlohmann::json& j) {
  const auto& p = j["particulars"];
  const auto& h = j["heave"];
  const auto& r = j["roll"];
  std::string s;
  s += fmt::format("barge L {:.2f} m, B {:.2f} m, D {:.2f} m, KG {:.2f} m, roll gyration {:.2f} m (rho {}, g {})\n",
                   p["length"].get<double>(), p["breadth"].get<double>(), p["draft"].get<double>(),
                   p["kg"].get<double>(), p["roll_gyration"].get<double>(), p["rho"].get<double>(),
                   p["g"].get<double>());
  const auto& hs = j["hydrostatics"];
  s += fmt::format("volume {:.1f} m3, KB {:.3f} m, BM {:.3f} m, GM {:.3f} m\n", hs["volume"].get<double>(),
                   hs["kb"].get<double>(), hs["bm"].get<double>(), hs["gm"].get<double>());
  s += fmt::format("heave added mass: C_A {:.4f} ({}); DNV read as seed (a/b = B/D) {:.4f}, image (a/b = B/2D) {:.4f}\n\n",
                   h["added_mass_coefficient"].get<double>(), h["added_mass_model"].get<std::string>(),
                   h["added_mass_coefficient_seed"].get<double>(), h["added_mass_coefficient_image"].get<double>());
  const auto row = [&](const char* name, const std::string& a, const std::string& b) {
    s += fmt::format("  {:<22} {:>16} {:>16}\n", name, a, b);
  };
  row("", "heave", "roll");
  row("mass / inertia", fmt_or_dash(h["mass"], "{:.4e}"), fmt_or_dash(r["inertia"], "{:.4e}"));
  row("added mass / inertia", fmt_or_dash(h["added_mass"], "{:.4e}"), fmt_or_dash(r["added_mass"], "{:.4e}"));
  row("stiffness", fmt_or_dash(h["stiffness"], "{:.4e}"), fmt_or_dash(r["stiffness"], "{:.4e}"));
  row("natural period [s]", fmt_or_dash(h["natural_period"], "{:.3f}"), fmt_or_dash(r["natural_period"], "{:.3f}"));
  if (j.contains("wave")) {
    const auto& w = j["wave"];
    s += fmt::format("\nwave H {:.2f} m, T {:.2f} s, speed {:.2f} m/s\n", w["height"].get<double>(),
                     w["period"].get<double>(), w["speed"].get<double>());
    row("heading [deg]", fmt_or_dash(h["heading_deg"], "{:.1f}"), fmt_or_dash(r["heading_deg"], "{:.1f}"));
    row("encounter freq [rad/s]", fmt_or_dash(h["encounter_frequency"], "{:.4f}"), fmt_or_dash(r["encounter_frequency"], "{:.4f}"));
    row("force amplitude", fmt_or_dash(h["force_amplitude"], "{:.4e}"), fmt_or_dash(r["force_amplitude"], "{:.4e}"));
    row("damping ratio", fmt_or_dash(h["damping_ratio"], "{:.3f}"), fmt_or_dash(r["damping_ratio"], "{:.3f}"));
    row("frequency ratio", fmt_or_dash(h["frequency_ratio"], "{:.3f}"), fmt_or_dash(r["frequency_ratio"], "{:.3f}"));
    row("DAF", fmt_or_dash(h["daf"], "{:.3f}"), fmt_or_dash(r["daf"], "{:.3f}"));
    row("amplitude [m | deg]", fmt_or_dash(h["amplitude"], "{:.4f}"), fmt_or_dash(r["amplitude"], "{:.3f}", 1.0 / kDeg));
    row("phase on crest [deg]", fmt_or_dash(h["phase"], "{:.1f}", 1.0 / kDeg), fmt_or_dash(r["phase"], "{:.1f}", 1.0 / kDeg));
    row("valid", h["validity"]["ok"].get<bool>() ? "yes" : "NO", r["validity"]["ok"].get<bool>() ? "yes" : "NO");
  }
  for (const auto& w : j["warnings"]) s += "  warning: " + w.get<std::string>() + "\n";
  return s;
}

// Columns of the sweep table: (header, JSON path, format, scale).
struct Column {
  const char* header;
  const char* dof;
  const char* key;
  const char* format;
  double scale;
};

std::vector<Column> sweep_columns(bool with_wave) {
  std::vector<Column> c{{"heave_Tn_s", "heave", "natural_period", "{:.4f}", 1.0},
                        {"roll_Tn_s", "roll", "natural_period", "{:.4f}", 1.0},
                        {"gm_m", "hydrostatics", "gm", "{:.4f}", 1.0},
                        {"heave_CA", "heave", "added_mass_coefficient", "{:.4f}", 1.0}};
  if (with_wave) {
    c.push_back({"heave_force_N", "heave", "force_amplitude", "{:.5e}", 1.0});
    c.push_back({"heave_daf", "heave", "daf", "{:.4f}", 1.0});
    c.push_back({"heave_amp_m", "heave", "amplitude", "{:.5f}", 1.0});
    c.push_back({"roll_moment_Nm", "roll", "force_amplitude", "{:.5e}", 1.0});
    c.push_back({"roll_daf", "roll", "daf", "{:.4f}", 1.0});
    c.push_back({"roll_amp_deg", "roll", "amplitude", "{:.4f}", 1.0 / kDeg});
    c.push_back({"heave_valid", "heave", "validity", "", 1.0});
    c.push_back({"roll_valid", "roll", "validity", "", 1.0});
  }
  return c;
}

// --compare: the strip engine on the same box, with half-circle (the same C_A
// as the closed form), Lewis and close-fit strips, beside the closed form.
// Heave and roll natural periods, and the RAO peaks over 0.1-2.5 rad/s (heave
// in head and beam seas, roll in beam seas). The strip runs get the closed
// form's roll damping ratio as extra linear roll damping; in heave they have
// their own radiation damping, the closed form its --heave-damping-ratio.
nlohmann::json compare_with_strips(const BargeCommandOptions& o) {
  workflow::BargeComparisonInput in;
  in.particulars.length = o.length;
  in.particulars.breadth = o.breadth;
  in.particulars.draft = o.draft;
  in.particulars.kg = o.kg;
  in.particulars.roll_gyration = o.roll_gyration;  // NaN: 0.35 B
  in.particulars.depth = o.depth;                  // NaN: 1.5 T
  in.heave_added_mass = ca_model(o.ca);
  in.environment.rho = o.rho;
  in.environment.g = o.g;
  in.heave_damping_ratio = std::isnan(o.damping_ratio) ? o.heave_damping_ratio : o.damping_ratio;
  in.roll_damping_ratio = std::isnan(o.damping_ratio) ? o.roll_damping_ratio : o.damping_ratio;
  return presentation::barge_comparison_json(workflow::compare_barge_with_strips(in));
}

std::string compare_text(const nlohmann::json& c) {
  const auto& m = c["methods"];
  presentation::TextTable t({"quantity", "closed form", "halfcircle", "lewis", "closefit"});
  auto row = [&](const std::string& label, auto get, double scale, const char* f) {
    std::vector<std::string> cells{label};
    const double ref = get(m["closed_form"]) * scale;
    for (const char* k : {"closed_form", "halfcircle", "lewis", "closefit"}) {
      const double v = get(m[k]) * scale;
      std::string cell = fmt::format(fmt::runtime(f), v);
      if (std::string(k) != "closed_form" && std::isfinite(ref) && ref != 0.0)
        cell += fmt::format(" ({:+.1f}%)", 100.0 * (v - ref) / ref);
      cells.push_back(cell);
    }
    t.add_row(cells);
  };
  auto num = [](const char* key) { return [key](const nlohmann::json& j) { return j[key].is_number() ? j[key].get<double>() : std::nan(""); }; };
  auto sub = [](const char* key, const char* field) {
    return [key, field](const nlohmann::json& j) { return j[key][field].get<double>(); };
  };
  row("heave natural period [s]", num("heave_natural_period"), 1.0, "{:.3f}");
  row("roll natural period [s]", num("roll_natural_period"), 1.0, "{:.3f}");
  row("heave added mass [kg]", num("heave_added_mass"), 1.0, "{:.4e}");
  row("roll added inertia [kg m2]", num("roll_added_inertia"), 1.0, "{:.4e}");
  row("heave RAO peak, head seas [m/m]", sub("heave_peak_head", "amplitude"), 1.0, "{:.3f}");
  row("  at period [s]", sub("heave_peak_head", "period"), 1.0, "{:.2f}");
  row("heave RAO peak, beam seas [m/m]", sub("heave_peak_beam", "amplitude"), 1.0, "{:.3f}");
  row("  at period [s]", sub("heave_peak_beam", "period"), 1.0, "{:.2f}");
  row("roll RAO peak, beam seas [deg/m]", sub("roll_peak_beam", "amplitude"), 180.0 / std::numbers::pi, "{:.3f}");
  row("  at period [s]", sub("roll_peak_beam", "period"), 1.0, "{:.2f}");
  return fmt::format("\nclosed form against the strip engine on the same box ({} strips; differences from the closed form)\n",
                     c["strips"].get<int>()) + t.str() +
         "(the peaks are searched over omega = 0.1-2.5 rad/s; for the closed form the peak of a 1 m wave is the RAO)\n";
}

// `seastrip barge CASE`: the dimensions, draft, KG, roll radius and density of
// a case whose hull is a box (its displaced volume equals L B T of its
// bounding box within 0.1%, and it floats without trim). Dimensions given on
// the command line as well win over the case's.
void take_case(BargeCommandOptions& o) {
  const workflow::CaseBox box = workflow::box_of_case(workflow::prepare_case(workflow::read_case_file(o.case_path)));
  auto set = [](double& target, double value) {
    if (std::isnan(target)) target = value;
  };
  set(o.length, box.particulars.length);
  set(o.breadth, box.particulars.breadth);
  set(o.draft, box.particulars.draft);
  set(o.depth, box.particulars.depth);
  set(o.kg, box.particulars.kg);
  set(o.roll_gyration, box.particulars.roll_gyration);  // stays NaN (0.35 B) when the case gives none
  o.rho = box.environment.rho;
  o.g = box.environment.g;
}

void run(const BargeCommandOptions& given) {
  BargeCommandOptions o = given;
  if (!o.case_path.empty()) take_case(o);
  if (o.compare) {
    if (!o.sweep.empty()) throw InputError("command line", "--compare", "cannot be combined with --sweep");
    if (o.output.format == Format::csv) throw InputError("command line", "--format", "csv needs --sweep");
    Evaluation e = evaluate(o);
    const nlohmann::json c = compare_with_strips(o);
    if (o.output.format == Format::json) {
      e.json["compare"] = c;
      emit(o.output, to_text(e.json));
      warn(e.warnings);
    } else {
      emit(o.output, single_text(e.json) + compare_text(c));
      if (!o.output.path.empty()) warn(e.warnings);
    }
    return;
  }
  if (o.sweep.empty()) {
    if (o.output.format == Format::csv)
      throw InputError("command line", "--format", "csv is a table: it needs --sweep");
    const Evaluation e = evaluate(o);
    if (o.output.format == Format::json) {
      emit(o.output, to_text(e.json));
      warn(e.warnings);  // also under "warnings" in the JSON
    } else {
      // Text shows the warnings beside the result; to stderr only when the
      // text goes to a file, so a terminal does not show them twice.
      emit(o.output, single_text(e.json));
      if (!o.output.path.empty()) warn(e.warnings);
    }
    return;
  }
  const Sweep sweep = parse_sweep(o.sweep);
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::string> warnings;
  for (double v : sweep.values) {
    BargeCommandOptions oi = o;
    set_parameter(oi, sweep.name, v);
    Evaluation e = evaluate(oi);
    for (const auto& w : e.warnings) warnings.push_back(fmt::format("{} = {:g}: {}", sweep.name, v, w));
    rows.push_back(std::move(e.json));
  }
  const bool with_wave = !std::isnan(o.wave_period) || sweep.name == "wave-period";
  if (!o.plot.empty()) {
    // Natural periods and, with a wave, the amplitudes against the swept parameter.
    auto series = [&](const char* label, const char* dof, const char* key, double scale) {
      presentation::PlotSeries ser;
      ser.label = label;
      ser.x = sweep.values;
      for (const auto& row : rows) {
        const auto& v = row[dof][key];
        ser.y.push_back(v.is_number() ? v.get<double>() * scale : std::nan(""));
      }
      return ser;
    };
    std::vector<presentation::PlotPanel> panels{{"natural periods", sweep.name, "s",
                                       {series("heave", "heave", "natural_period", 1.0),
                                        series("roll", "roll", "natural_period", 1.0)},
                                       true}};
    if (with_wave) {
      panels.push_back({"heave amplitude", sweep.name, "m", {series("heave", "heave", "amplitude", 1.0)}, true});
      panels.push_back({"roll amplitude", sweep.name, "deg", {series("roll", "roll", "amplitude", 1.0 / kDeg)}, true});
    }
    io::write_file_atomically(o.plot, presentation::plot_svg(panels, static_cast<int>(panels.size()),
                                                   fmt::format("barge closed forms: sweep of {}", sweep.name)));
  }
  if (o.output.format == Format::json) {
    emit(o.output, to_text({{"sweep", {{"parameter", sweep.name}, {"values", sweep.values}}}, {"rows", rows}}));
  } else {
    const auto columns = sweep_columns(with_wave);
    const bool csv = o.output.format == Format::csv;
    std::string s;
    const auto cell = [&](const std::string& text, bool first) {
      if (csv) s += (first ? "" : ",") + text;
      else s += fmt::format("{:>15}", text);
    };
    cell(sweep.name, true);
    for (const auto& c : columns) cell(c.header, false);
    s += "\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      cell(fmt::format("{:g}", sweep.values[i]), true);
      for (const auto& c : columns) {
        const auto& dof = rows[i][c.dof];
        std::string text = "-";
        if (dof.contains(c.key) && dof[c.key].is_object())
          text = dof[c.key]["ok"].get<bool>() ? "yes" : "no";  // validity: details in JSON
        else if (dof.contains(c.key))
          text = fmt_or_dash(dof[c.key], c.format, c.scale);
        cell(csv && text == "-" ? "" : text, false);
      }
      s += "\n";
    }
    emit(o.output, s);
  }
  warn(warnings);
}

}  // namespace

void add_barge_command(CLI::App& app) {
  auto opt = std::make_shared<BargeCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "barge", "Closed-form heave and roll of a box barge (the seed report's model)");
  cmd->add_option("case", opt->case_path, "Case file whose hull is a box (instead of --length ... --kg)");
  cmd->add_option("--length", opt->length, "Length L [m]");
  cmd->add_option("--breadth", opt->breadth, "Breadth B [m]");
  cmd->add_option("--draft", opt->draft, "Draft D [m]");
  cmd->add_option("--kg", opt->kg, "Centre of gravity above the keel KG [m]");
  cmd->add_option("--roll-gyration", opt->roll_gyration, "Roll radius of gyration about G [m] (default 0.35 B)");
  cmd->add_option("--depth", opt->depth, "Moulded depth [m], for the freeboard limits (optional)");
  cmd->add_option("--wave-height", opt->wave_height, "Wave height H [m] (default 2: unit amplitude, i.e. RAOs)");
  cmd->add_option("--wave-period", opt->wave_period, "Wave period T [s]; without it only the coefficients");
  cmd->add_option("--heading", opt->heading_deg,
                  "Wave direction of travel [deg], 180 = head seas (default: heave 180, roll 90)");
  cmd->add_option("--speed", opt->speed, "Forward speed U [m/s]")->default_str("0");
  cmd->add_option("--damping-ratio", opt->damping_ratio, "Damping ratio for both heave and roll");
  auto* heave_ratio =
      cmd->add_option("--heave-damping-ratio", opt->heave_damping_ratio, "Heave damping ratio")->default_str("0.10");
  cmd->add_flag("--heave-radiated-damping", opt->heave_radiated_damping,
                "Heave damping from the radiated waves of the half circle (seed eq. 3.39) instead of a ratio")
      ->excludes(heave_ratio);
  cmd->add_option("--roll-damping-ratio", opt->roll_damping_ratio, "Roll damping ratio")->default_str("0.05");
  const std::map<std::string, CaOption> ca{{"seed", CaOption::seed}, {"image", CaOption::image}, {"none", CaOption::none}};
  cmd->add_option("--ca", opt->ca,
                  "Heave added-mass coefficient: seed (DNV, a/b = B/D), image (DNV, a/b = B/2D), none (C_A = 1, half circle)")
      ->transform(CLI::CheckedTransformer(ca, CLI::ignore_case))
      ->default_str("seed");
  auto* coefficient = cmd->add_option("--roll-added-coefficient", opt->roll_added_coefficient,
                                      "Roll added inertia as a fraction of I44 (default: half circle about G)");
  auto* total = cmd->add_option("--roll-added-inertia", opt->roll_added_inertia, "Roll added inertia about G [kg m^2]")
      ->excludes(coefficient);
  cmd->add_flag("--roll-added-lewis", opt->roll_added_lewis,
                "Roll added inertia from the Lewis form of the barge's section (infinite frequency), moved to G")
      ->excludes(coefficient)
      ->excludes(total);
  cmd->add_option("--rho", opt->rho, "Water density [kg/m^3]")->default_str("1025");
  cmd->add_option("--g", opt->g, "Gravity [m/s^2]")->default_str("9.81");
  cmd->add_option("--sweep", opt->sweep,
                  "NAME=FROM:TO:N, NAME one of length, breadth, draft, kg, roll-gyration, wave-period, "
                  "wave-height, heading, speed: a table (text, CSV or JSON)");
  cmd->add_option("--plot", opt->plot, "With --sweep: draw the sweep into this SVG file");
  cmd->add_flag("--compare", opt->compare,
                "Also run the strip engine on the same box (half-circle, Lewis, close-fit strips) and show both");
  add_output_options(*cmd, opt->output, /*offer_csv=*/true);
  cmd->callback([opt]() { run(*opt); });
}

}  // namespace seastrip::cli
