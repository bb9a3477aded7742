#include "seastrip/workflow/run.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <utility>

#include "seastrip/core/error.hpp"
#include "seastrip/section/section_options.hpp"

namespace seastrip::workflow {

std::vector<std::string> CaseRun::warnings() const {
  std::vector<std::string> all = prepared.warnings;
  all.insert(all.end(), result.warnings.begin(), result.warnings.end());
  return all;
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
    if (run.input.environment.deep_water()) {
      // One StripTheory for the run and the mean forces: they reuse its cached
      // sections (about 1.5% more time; docs/performance.md#bench_drift).
      SeakeepingWithMeanDrift both = run_seakeeping_with_mean_drift(run.input, *run.model, {}, progress);
      run.result = std::move(both.seakeeping);
      run.drift = std::move(both.drift);
    } else {
      // The mean-force formulas (drift/mean_drift.hpp) are deep-water ones: in
      // finite depth the run has none, and says so where they would be written.
      run.result = run_seakeeping(run.input, *run.model, progress);
      run.drift.warnings.push_back(fmt::format(
          "mean wave forces: not computed in water of finite depth ({:g} m); the drift module's formulas are for deep water",
          run.input.environment.depth));
    }
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(run.prepared.case_file.path.string(), "analysis", e.what());
  }
  // The strip layout is the slicer's, which the engine does not see: beside the strip count.
  auto& record = run.result.numerics;
  auto count = std::find_if(record.begin(), record.end(), [](const NumericSetting& s) { return s.name == "strips"; });
  record.insert(count == record.end() ? record.end() : count + 1,
                {"strip_spacing", std::string(analysis.strips.spacing == StripSpacing::cosine ? "cosine" : "uniform")});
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
