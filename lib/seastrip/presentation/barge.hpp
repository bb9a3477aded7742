#pragma once
// The text and JSON forms of the barge closed forms and of their comparison
// with the strip engine (workflow/barge.hpp).

#include <nlohmann/json.hpp>

#include "seastrip/workflow/barge.hpp"

namespace seastrip::presentation {

// `seastrip barge --compare --format json`'s "compare" object: strips,
// omega_range, and per method the periods, added inertias and RAO peaks
// ({amplitude, period}) in head (heave) and beam seas (heave, roll).
nlohmann::json barge_comparison_json(const workflow::BargeComparison& comparison);

}  // namespace seastrip::presentation
