#pragma once
// What the HTML report shows beyond the run itself, computed once for every
// front end: the closed-form barge beside the strip engine where the hull is
// a box (with the defaults of `seastrip barge CASE --compare`, so the numbers
// are the same), and the case's operability block evaluated over its scatter
// diagram (as `seastrip operability CASE` does).

#include <optional>
#include <string>
#include <vector>

#include "seastrip/workflow/barge.hpp"
#include "seastrip/workflow/operability.hpp"
#include "seastrip/workflow/run.hpp"

namespace seastrip::workflow {

struct ReportExtras {
  std::optional<BargeComparison> barge;
  std::string barge_note;  // why there is no comparison (the hull is not a box)
  std::optional<CaseOperabilityResult> operability;
  std::vector<std::string> warnings;  // of the run, the comparison and the operability, in that order
};

ReportExtras report_extras(const CaseRun& run);

}  // namespace seastrip::workflow
