#include "seastrip/workflow/report.hpp"

#include <fmt/format.h>

#include "seastrip/core/error.hpp"

namespace seastrip::workflow {

ReportExtras report_extras(const CaseRun& run) {
  ReportExtras out;
  out.warnings = run.warnings();
  try {
    const CaseBox box = box_of_case(run.prepared);
    BargeComparisonInput ci;
    ci.particulars = box.particulars;
    ci.environment = box.environment;
    out.barge = compare_barge_with_strips(ci);
    for (const auto& m : out.barge->methods)
      for (const auto& w : m.warnings) out.warnings.push_back("barge comparison, " + m.name + ": " + w);
  } catch (const InputError& e) {
    out.barge_note = fmt::format("Not applicable: {}", e.what());
  }
  if (const auto& ob = run.prepared.case_file.operability; ob && !ob->scatter.empty()) {
    out.operability = evaluate_operability(run, operability_job(run.prepared.case_file));
    // The run's warnings are in already; the evaluation's own follow.
    const auto& own = out.operability->evaluated.result.warnings;
    out.warnings.insert(out.warnings.end(), own.begin(), own.end());
  }
  return out;
}

}  // namespace seastrip::workflow
