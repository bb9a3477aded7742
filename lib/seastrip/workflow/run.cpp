#include "seastrip/workflow/run.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include "seastrip/core/error.hpp"
#include "seastrip/section/section_options.hpp"
#include "seastrip/workflow/validity.hpp"

namespace seastrip::workflow {

std::vector<std::string> CaseRun::warnings() const {
  std::vector<std::string> all = prepared.warnings;
  all.insert(all.end(), result.warnings.begin(), result.warnings.end());
  return all;
}

namespace {

// The patterns of the warnings' numbers, scanned by hand: std::regex took 2% of
// a Wigley run and more of the North Sea barge's (thousands of section
// warnings), for three fixed patterns. Each function gives what the ECMAScript
// pattern in its comment matches at s[p] (its length, 0 for no match); nothing
// follows the patterns' optional parts that could make the regex backtrack out
// of them, so the greedy scan is the regex's match.
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_sign(char c) { return c == '+' || c == '-'; }

// [eE][-+]?[0-9]+
std::size_t exponent_length(std::string_view s, std::size_t p) {
  if (p >= s.size() || (s[p] != 'e' && s[p] != 'E')) return 0;
  std::size_t i = p + 1;
  if (i < s.size() && is_sign(s[i])) ++i;
  const std::size_t digits = i;
  while (i < s.size() && is_digit(s[i])) ++i;
  return i > digits ? i - p : 0;
}

// [-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?  (a number as the warnings print it, loosely)
std::size_t loose_number_length(std::string_view s, std::size_t p) {
  std::size_t i = p;
  if (i < s.size() && is_sign(s[i])) ++i;
  const std::size_t body = i;
  while (i < s.size() && (is_digit(s[i]) || s[i] == '.')) ++i;
  if (i == body) return 0;
  return i + exponent_length(s, i) - p;
}

// [-+]?[0-9]+(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?
std::size_t number_length(std::string_view s, std::size_t p) {
  std::size_t i = p;
  if (i < s.size() && is_sign(s[i])) ++i;
  const std::size_t digits = i;
  while (i < s.size() && is_digit(s[i])) ++i;
  if (i == digits) return 0;
  if (i < s.size() && s[i] == '.')
    for (++i; i < s.size() && is_digit(s[i]);) ++i;
  return i + exponent_length(s, i) - p;
}

// The number after the first "omega = " that has one: regex_search of
// "omega = ([-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?)", its group; nullopt if none.
std::optional<std::string_view> omega_of(std::string_view w) {
  constexpr std::string_view tag = "omega = ";
  for (std::size_t q = w.find(tag); q != std::string_view::npos; q = w.find(tag, q + 1))
    if (const std::size_t n = loose_number_length(w, q + tag.size())) return w.substr(q + tag.size(), n);
  return std::nullopt;
}

// The "strip N at x = X m: " strip theory puts before a section's warning:
// "^strip ([0-9]+) at x = ([-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?) m: ".
struct StripPrefix {
  std::string_view strip, x;
  std::size_t length = 0;
};
std::optional<StripPrefix> strip_prefix_of(std::string_view w) {
  constexpr std::string_view head = "strip ", at = " at x = ", tail = " m: ";
  if (!w.starts_with(head)) return std::nullopt;
  std::size_t i = head.size();
  while (i < w.size() && is_digit(w[i])) ++i;
  if (i == head.size() || w.substr(i, at.size()) != at) return std::nullopt;
  StripPrefix out;
  out.strip = w.substr(head.size(), i - head.size());
  i += at.size();
  const std::size_t n = loose_number_length(w, i);
  if (n == 0 || w.substr(i + n, tail.size()) != tail) return std::nullopt;
  out.x = w.substr(i, n);
  out.length = i + n + tail.size();
  return out;
}

// Every number blanked: regex_replace(body, "[-+]?[0-9]+(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?", "#").
std::string numbers_blanked(std::string_view body) {
  std::string out;
  out.reserve(body.size());
  for (std::size_t i = 0; i < body.size();) {
    if (const std::size_t n = number_length(body, i)) {
      out += '#';
      i += n;
    } else {
      out += body[i++];
    }
  }
  return out;
}

}  // namespace

ScannedWarning scan_warning(std::string_view w) {
  ScannedWarning out;
  const std::optional<std::string_view> omega = omega_of(w);
  if (!omega) return out;
  out.omega = std::string(*omega);
  const std::optional<StripPrefix> strip = strip_prefix_of(w);
  if (strip) out.strip = std::string(strip->strip), out.x = std::string(strip->x);
  out.family = numbers_blanked(w.substr(strip ? strip->length : 0));
  return out;
}

std::vector<std::string> collapse_repeated_warnings(const std::vector<std::string>& warnings) {
  // A warning is per frequency if it names "omega = <number>"; its family is
  // the sentence with every number blanked and the "strip N at x = X m: "
  // that strip theory puts in front of a section's warning removed.
  struct Family {
    std::size_t first = 0, count = 0;
    double omega_min = std::numeric_limits<double>::infinity(), omega_max = -std::numeric_limits<double>::infinity();
    std::set<int> strips;
    double x_min = std::numeric_limits<double>::infinity(), x_max = -std::numeric_limits<double>::infinity();
  };
  std::vector<std::string> keys(warnings.size());
  std::map<std::string, Family> families;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < warnings.size(); ++i) {
    const std::string& w = warnings[i];
    ScannedWarning scan = scan_warning(w);
    if (scan.omega.empty()) continue;
    keys[i] = std::move(scan.family);
    Family& f = families[keys[i]];
    if (f.count == 0) f.first = i;
    if (!seen.insert(w).second) continue;  // the same sentence again: not another occurrence
    ++f.count;
    const double om = std::stod(scan.omega);
    f.omega_min = std::min(f.omega_min, om);
    f.omega_max = std::max(f.omega_max, om);
    if (!scan.strip.empty()) {
      f.strips.insert(std::stoi(scan.strip));
      const double x = std::stod(scan.x);
      f.x_min = std::min(f.x_min, x);
      f.x_max = std::max(f.x_max, x);
    }
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < warnings.size(); ++i) {
    if (keys[i].empty()) {
      out.push_back(warnings[i]);
      continue;
    }
    const Family& f = families.at(keys[i]);
    if (f.first != i) continue;
    if (f.count == 1) {
      out.push_back(warnings[i]);
      continue;
    }
    std::string where;
    if (!f.strips.empty())
      where = fmt::format(", at {} strip{} between x = {:.4g} and {:.4g} m", f.strips.size(),
                          f.strips.size() == 1 ? "" : "s", f.x_min, f.x_max);
    out.push_back(fmt::format("{} [and {} more like it: {} in all, at omega = {:.4g} to {:.4g} rad/s{}]", warnings[i],
                              f.count - 1, f.count, f.omega_min, f.omega_max, where));
  }
  return out;
}

CaseRun run_prepared_case(PreparedCase prepared, const Progress& progress) {
  CaseRun run;
  run.prepared = std::move(prepared);
  run.input = seakeeping_input(run.prepared);
  const AnalysisOptions& analysis = run.prepared.case_file.analysis;
  run.model = make_section_model(analysis.method, analysis.numerics.section);
  // A section or the equations of motion failing at some condition is this
  // case's input at that condition: the message says which (strip and x,
  // wave frequency, heading, speed); this adds the case file.
  try {
    // One StripTheory for the run and the mean forces: they reuse its cached
    // sections (about 1.5% more time; docs/performance.md#bench_drift). In
    // finite depth the mean forces take the depth's wavenumber and momentum
    // flux, and say which of their parts are deep-water forms.
    SeakeepingWithMeanDrift both =
        run_seakeeping_with_mean_drift(run.input, *run.model, run.prepared.case_file.mean_drift.options, progress);
    run.result = std::move(both.seakeeping);
    run.drift = std::move(both.drift);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(run.prepared.case_file.path.string(), "analysis", e.what());
  }
  run.result.warnings = collapse_repeated_warnings(run.result.warnings);
  // The strip layout is the slicer's, which the engine does not see: beside the strip count.
  auto& record = run.result.numerics;
  auto count = std::find_if(record.begin(), record.end(), [](const NumericSetting& s) { return s.name == "strips"; });
  record.insert(count == record.end() ? record.end() : count + 1,
                {"strip_spacing", std::string(name_of(kStripSpacingNames, analysis.strips.spacing))});
  return run;
}

CaseRun run_case(const CaseFile& case_file, const Progress& progress) {
  return run_prepared_case(prepare_case(case_file), progress);
}

CaseRun run_case(const std::filesystem::path& case_path, const Progress& progress) {
  return run_case(read_case_file(case_path), progress);
}

io::HydroDatabase hydro_database(const CaseRun& run, bool with_sectional) {
  const PreparedCase& pc = run.prepared;
  const SeakeepingInput& input = run.input;
  const SectionModel& model = *run.model;
  io::HydroDatabase db = io::make_database(input, run.result);
  db.case_name = pc.case_file.name;
  db.method = std::string(model.name());
  for (const auto& w : pc.warnings) db.warnings.push_back(w);
  db.validity = validity_flags(run);
  for (const ValidityFlag& f : kValidityFlags) db.validity_meanings.push_back(fmt::format("{}: {}", f.name, f.meaning));
  if (!run.drift.force.empty()) {
    db.mean_drift_force = ResultGrid<std::array<double, 3>>(run.drift.force.shape());
    std::ranges::transform(run.drift.force.values(), db.mean_drift_force.values().begin(),
                           [](const MeanWaveForce& f) { return std::array<double, 3>{f.surge, f.sway, f.yaw}; });
    for (const auto& w : run.drift.warnings) db.warnings.push_back(w);
    db.mean_drift_method = fmt::format("{}{}", to_string(run.drift.options.added_resistance),
                                       run.drift.options.short_wave_correction ? " with Faltinsen's short-wave term" : "");
  }
  db.added_mass_infinite_frequency = infinite_frequency_added_mass(
      input.strips, model, input.environment, input.hydrostatics.centre_of_gravity, input.hydrostatics.displacement_mass,
      input.strip_theory);
  if (with_sectional) {
    io::SectionalTable t;
    for (const Strip& s : input.strips) {
      t.x.push_back(s.x);
      t.length.push_back(s.length);
    }
    t.coefficients.resize(input.omega.size());
    for (auto& row : t.coefficients) row.resize(input.strips.size());
    for (std::size_t i = 0; i < input.strips.size(); ++i) {
      if (input.strips[i].section.empty()) continue;
      const auto prepared = model.prepare_section(input.strips[i].section);
      for (std::size_t w = 0; w < input.omega.size(); ++w)
        t.coefficients[w][i] = prepared->solve(input.omega[w], input.environment)->coefficients();
    }
    db.sectional = std::move(t);
  }
  return db;
}

}  // namespace seastrip::workflow
