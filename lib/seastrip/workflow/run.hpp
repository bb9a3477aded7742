#pragma once
// Running a case: the prepared case through strip theory with its own section
// method, and the labelled hydrodynamic database of the run that every
// exporter reads.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "seastrip/drift/mean_drift.hpp"
#include "seastrip/io/database.hpp"
#include "seastrip/motion/seakeeping.hpp"
#include "seastrip/section/section_model.hpp"
#include "seastrip/workflow/prepared_case.hpp"

namespace seastrip::workflow {

// A case read, prepared and run: what `coefficients`, `rao`, `response`,
// `operability`, `export` and the report share.
struct CaseRun {
  PreparedCase prepared;
  SeakeepingInput input;
  SeakeepingResult result;
  std::shared_ptr<const SectionModel> model;  // the case's section method, as run
  // The mean (second-order) wave forces per unit wave amplitude squared, from
  // the same strips (drift/mean_drift.hpp: Gerritsma-Beukelman added
  // resistance with Faltinsen's short-wave term in surge, the strips'
  // reflection in sway and yaw). Its warnings are its own: only the outputs
  // that carry the mean forces show them. In finite depth with the depth's
  // wavenumber and momentum flux (a warning names the parts that stay
  // deep-water forms).
  MeanDriftResult drift;

  // Every warning of the preparation and the run, in that order (the run's
  // per-frequency repeats already collapsed, collapse_repeated_warnings).
  std::vector<std::string> warnings() const;
};

// Warnings that repeat per frequency (the same sentence but for the strip, the
// frequency and the other numbers in it, e.g. a Lewis multipole series that
// does not converge) collapsed into the first of them with how many there
// were and the range of omega and of the strips they came from; every other
// warning kept as it is, in its place.
std::vector<std::string> collapse_repeated_warnings(const std::vector<std::string>& warnings);

// What collapse_repeated_warnings reads from one warning (declared for its
// test): the number after the first "omega = " that has one (empty: not a
// per-frequency warning), the strip number and x of a "strip N at x = X m: "
// prefix (empty when there is none), and the family, the sentence after that
// prefix with every number replaced by '#'.
struct ScannedWarning {
  std::string omega, strip, x, family;
  bool operator==(const ScannedWarning&) const = default;
};
ScannedWarning scan_warning(std::string_view warning);

// Called with (done, total) as the frequencies are solved (a progress bar).
using Progress = SeakeepingProgress;

// Reads the case file, prepares it and runs it. Throws InputError naming the
// file and field for bad input.
CaseRun run_case(const std::filesystem::path& case_path, const Progress& progress = {});
// The same for a case already read (a front end that built or changed it).
CaseRun run_case(const CaseFile& case_file, const Progress& progress = {});
// The same for a case already prepared (the export checks its paths in between).
CaseRun run_prepared_case(PreparedCase prepared, const Progress& progress = {});

// The database of a run with the case's name, method, warnings and, through
// the section model, the infinite-frequency added mass and the sectional
// coefficients (one more section solve per strip and frequency:
// `with_sectional = false` skips that).
io::HydroDatabase hydro_database(const CaseRun& run, bool with_sectional = true);

}  // namespace seastrip::workflow
