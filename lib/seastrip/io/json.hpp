#pragma once
// JSON forms of seastrip's results, with the keys of the interface contract
// (DESIGN.md "CLI"). SI units, radians.

#include <nlohmann/json.hpp>

#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/geometry/section.hpp"
#include "seastrip/io/hull_files.hpp"

namespace seastrip::io {

nlohmann::json to_json(const Hydrostatics& h);
nlohmann::json to_json(const Section& s);
nlohmann::json matrix_to_json(const Eigen::MatrixXd& m);

// `seastrip hydrostatics`: the mesh route at the top level (the contract's
// keys), the strip route under "from_strips", the mesh checks under "mesh".
nlohmann::json hydrostatics_json(const PreparedCase& pc);
// `seastrip sections`: one object per strip.
nlohmann::json sections_json(const PreparedCase& pc);

}  // namespace seastrip::io
