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
    OperabilityJob job = operability_job(run.prepared.case_file);
    CaseOperabilityResult r;
    r.job = std::move(job);
    r.viscous_roll_damping = run.input.roll_damping.viscous != ViscousRollDamping::none;
    r.evaluated = evaluate_case_operability(run.input, run.result, r.job.scatter, ob->options);
    r.warnings = r.evaluated.result.warnings;
    out.warnings.insert(out.warnings.end(), r.warnings.begin(), r.warnings.end());
    out.operability = std::move(r);
  }
  return out;
}

}  // namespace seastrip::workflow
