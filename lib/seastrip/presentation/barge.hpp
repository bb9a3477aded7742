#pragma once
// The text and JSON forms of the barge closed forms and of their comparison
// with the strip engine (workflow/barge.hpp).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "seastrip/workflow/barge.hpp"

namespace seastrip::presentation {

// `seastrip barge`'s JSON (particulars, hydrostatics, heave and roll with,
// given a wave, the response and its validity checks, warnings) and text.
nlohmann::json barge_json(const workflow::BargeEvaluation& evaluation);
std::string barge_text(const workflow::BargeEvaluation& evaluation);
// A sweep over one parameter: a row per value (text columns, or CSV).
std::string barge_sweep_table(const std::string& parameter, const std::vector<double>& values,
                              const std::vector<workflow::BargeEvaluation>& rows, bool with_wave, bool csv);
// The comparison's table (`seastrip barge --compare`).
std::string barge_comparison_text(const workflow::BargeComparison& comparison);

// `seastrip barge --compare --format json`'s "compare" object: strips,
// omega_range, and per method the periods, added inertias and RAO peaks
// ({amplitude, period}) in head (heave) and beam seas (heave, roll).
nlohmann::json barge_comparison_json(const workflow::BargeComparison& comparison);

}  // namespace seastrip::presentation
