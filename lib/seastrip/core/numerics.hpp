#pragma once
// The numerical settings a result was computed with, as data: the section
// method, each of its options and strip theory's, with defaults resolved (the
// lid panels close-fit chose, whether the transom terms were applied). Every
// result carries them (SeakeepingResult::numerics, io::HydroDatabase) so that
// its JSON, netCDF and report say how it was made (docs/design.md#rules:
// results are typed structs, formatted by presentation). Names are the keys of
// the case file's `analysis.numerics` block, so a result's settings can be
// given back to reproduce it.

#include <string>
#include <variant>
#include <vector>

namespace seastrip {

struct NumericSetting {
  std::string name;
  std::variant<bool, int, double, std::string> value;
};

using NumericSettings = std::vector<NumericSetting>;

}  // namespace seastrip
