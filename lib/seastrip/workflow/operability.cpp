#include "seastrip/workflow/operability.hpp"

#include <utility>

#include "seastrip/core/error.hpp"
#include "seastrip/io/scatter_file.hpp"

namespace seastrip::workflow {

OperabilityJob operability_job(const CaseFile& case_file, const std::filesystem::path& scatter) {
  if (!case_file.operability)
    throw InputError(case_file.path.string(), "operability",
                     "missing: give an 'operability:' block with 'criteria' (and 'scatter' or --scatter)");
  OperabilityJob job;
  job.scatter_path = scatter.empty() ? case_file.operability->scatter : scatter;
  if (job.scatter_path.empty())
    throw InputError("command line", "--scatter",
                     "no scatter diagram: give --scatter FILE or operability.scatter in the case");
  job.scatter = io::read_scatter_file(job.scatter_path);
  return job;
}

CaseOperabilityResult evaluate_operability(const CaseRun& run, OperabilityJob job) {
  CaseOperabilityResult out;
  out.job = std::move(job);
  const OperabilityOptions& options = run.prepared.case_file.operability->options;
  out.viscous_roll_damping = run.input.roll_damping.viscous != ViscousRollDamping::none;
  out.evaluated = evaluate_case_operability(run.input, run.result, out.job.scatter, options);
  out.warnings = run.warnings();
  out.warnings.insert(out.warnings.end(), out.evaluated.result.warnings.begin(), out.evaluated.result.warnings.end());
  return out;
}

}  // namespace seastrip::workflow
