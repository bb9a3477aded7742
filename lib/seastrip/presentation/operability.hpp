#pragma once
// The text and JSON forms of a case's operability (workflow/operability.hpp):
// the criteria, % of time operable per speed and heading, the limiting Hs
// against the period overall and per criterion, the cargo design accelerations.

#include <nlohmann/json.hpp>
#include <string>

#include "seastrip/workflow/operability.hpp"

namespace seastrip::presentation {

nlohmann::json operability_json(const workflow::CaseRun& run, const workflow::CaseOperabilityResult& result);
std::string operability_text(const workflow::CaseRun& run, const workflow::CaseOperabilityResult& result);

}  // namespace seastrip::presentation
