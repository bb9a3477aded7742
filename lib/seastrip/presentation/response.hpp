#pragma once
// The text and JSON forms of a case's short-term response (workflow/response.hpp),
// and the one-line label and JSON of a sea state's spectrum that `response`,
// `operability` and the report share.

#include <nlohmann/json.hpp>
#include <string>

#include "seastrip/wave/spectrum.hpp"
#include "seastrip/workflow/response.hpp"

namespace seastrip::presentation {

// One line naming the spectrum and its parameters (Torsethaugen with its
// wind-sea / swell split), and the same as JSON {type, hs, tp, ...}.
std::string spectrum_label(const WaveSpectrum& spectrum);
nlohmann::json spectrum_json(const WaveSpectrum& spectrum);

// `seastrip response`: the statistics per speed and heading of the six motions
// and of the case's points, their relative motion and exceedances, and the
// roll damping's linearisation for the sea where the case has viscous damping.
nlohmann::json response_json(const workflow::CaseRun& run, const workflow::CaseResponse& response);
std::string response_text(const workflow::CaseRun& run, const workflow::CaseResponse& response);

}  // namespace seastrip::presentation
