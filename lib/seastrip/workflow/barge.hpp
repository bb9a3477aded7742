#pragma once
// The seed report's closed-form box barge (lib/seastrip/barge) beside the
// strip engine on the same box: what `seastrip barge --compare` prints and the
// HTML report shows for a case whose hull is a box. In the workflow layer
// because it is the one place that uses both the barge module and the strip
// chain (barge sits beside the chain on core and wave only).

#include <string>
#include <vector>

#include "seastrip/barge/barge.hpp"
#include "seastrip/workflow/prepared_case.hpp"

namespace seastrip::workflow {

struct BargeComparisonInput {
  BargeParticulars particulars;  // depth NaN: 1.5 T for the generated box; roll_gyration NaN: 0.35 B
  HeaveAddedMassModel heave_added_mass = HeaveAddedMassModel::dnv_seed;  // the closed form's C_A
  Environment environment;
  double heave_damping_ratio = 0.10;  // the closed form's heave damping (the strips have their own radiation damping)
  double roll_damping_ratio = 0.05;   // the closed form's, and the strips' extra linear roll damping
  int strips = 40;
};

// One model's numbers; RAO amplitudes over BargeComparison::omega, per unit wave amplitude.
struct BargeMethodResult {
  std::string name;  // closed_form, halfcircle, lewis, closefit
  double heave_natural_period = 0, roll_natural_period = 0;  // [s]; roll NaN when GM <= 0 (closed form)
  double heave_added_mass = 0, roll_added_inertia = 0;       // [kg], [kg m^2] about G
  std::vector<double> heave_head, heave_beam, roll_beam;     // [m/m], [m/m], [rad/m]
  std::vector<std::string> warnings;                         // strip runs only
};

struct BargeComparison {
  std::size_t strips = 0;
  std::vector<double> omega;              // wave frequencies [rad/s], 0.1-2.5
  std::vector<BargeMethodResult> methods; // closed form first, then halfcircle (the closed form's C_A), lewis, closefit
};

// The strip engine on a box of the barge's dimensions (uniform strips) in head
// and beam seas at zero speed, with half-circle, Lewis and close-fit sections,
// and the closed form over the same frequencies.
BargeComparison compare_barge_with_strips(const BargeComparisonInput& input);


// The box a case's hull is, for the closed forms: length, breadth and depth
// of its bounding box, the case's draft, KG and roll radius (NaN when the case
// gives none), and its water. Throws InputError when the hull is not a box
// (displaced volume off L B T by more than 0.1%) or floats trimmed.
struct CaseBox {
  BargeParticulars particulars;
  Environment environment;
};
CaseBox box_of_case(const PreparedCase& pc);

}  // namespace seastrip::workflow
