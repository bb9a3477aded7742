#include "seastrip/workflow/barge.hpp"

#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <numbers>

#include "seastrip/core/error.hpp"
#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/geometry/parametric.hpp"
#include "seastrip/geometry/slicer.hpp"
#include "seastrip/motion/seakeeping.hpp"
#include "seastrip/section/half_circle.hpp"
#include "seastrip/section/section_model.hpp"

namespace seastrip::workflow {

BargeComparison compare_barge_with_strips(const BargeComparisonInput& in) {
  BargeParticulars p = in.particulars;
  const double L = p.length, B = p.breadth, T = p.draft;
  if (std::isnan(p.roll_gyration)) p.roll_gyration = 0.35 * B;
  const double depth = std::isnan(p.depth) ? 1.5 * T : p.depth;
  LoadingCondition lc;
  lc.draft = T;
  lc.kg = p.kg;
  lc.gyration = {p.roll_gyration, 0.25 * L, 0.25 * L};
  const FloatingHull hull = place_in_body_frame(box_barge(L, B, depth), lc);
  SeakeepingInput run;
  run.strips = MeshSlicer(hull.mesh).strips({in.strips, StripSpacing::uniform});
  run.hydrostatics = evaluate_hydrostatics(integrate_wetted_mesh(hull.mesh), lc, hull.z_keel, in.environment);
  run.gyration = lc.gyration;
  run.environment = in.environment;
  for (int i = 0; i < 80; ++i) run.omega.push_back(0.1 + 2.4 * i / 79.0);
  run.headings = {std::numbers::pi, 0.5 * std::numbers::pi};
  run.speeds = {0.0};
  run.roll_damping.critical_fraction = in.roll_damping_ratio;

  BargeComparison out;
  out.strips = run.strips.size();
  out.omega = run.omega;
  BargeOptions bo;
  bo.heave_added_mass = in.heave_added_mass;
  const Barge barge(p, bo, in.environment);
  {
    BargeMethodResult m;
    m.name = "closed_form";
    m.heave_natural_period = barge.heave_natural_period();
    m.roll_natural_period = barge.roll_natural_period();
    m.heave_added_mass = barge.heave_added_mass();
    m.roll_added_inertia = barge.roll_added_inertia();
    const DampingSpec hd = DampingSpec::ratio(in.heave_damping_ratio);
    const DampingSpec rd = DampingSpec::ratio(in.roll_damping_ratio);
    for (double w : run.omega) {
      m.heave_head.push_back(barge.respond({1.0, w, std::numbers::pi, 0.0}, hd, rd).heave.amplitude);
      const BargeResponse beam = barge.respond({1.0, w, 0.5 * std::numbers::pi, 0.0}, hd, rd);
      m.heave_beam.push_back(beam.heave.amplitude);
      m.roll_beam.push_back(beam.roll.amplitude);
    }
    out.methods.push_back(std::move(m));
  }
  // Half-circle strips with the closed form's C_A, so that model differs from
  // the closed form only in what strip theory adds (frequency, damping, ends).
  const double ca = barge.heave_added_mass_coefficient().value;
  for (const char* name : {"halfcircle", "lewis", "closefit"}) {
    std::unique_ptr<SectionModel> model;
    if (std::string(name) == "halfcircle")
      model = std::make_unique<HalfCircleSectionModel>(HalfCircleOptions{ca});
    else
      model = make_section_model(name);
    const SeakeepingResult r = run_seakeeping(run, *model);
    BargeMethodResult m;
    m.name = name;
    m.heave_natural_period = r.heave.period;
    m.roll_natural_period = r.roll.period;
    m.heave_added_mass = r.heave.added;
    m.roll_added_inertia = r.roll.added;
    for (std::size_t w = 0; w < run.omega.size(); ++w) {
      m.heave_head.push_back(std::abs(r.motion[0][0][w](2)));
      m.heave_beam.push_back(std::abs(r.motion[0][1][w](2)));
      m.roll_beam.push_back(std::abs(r.motion[0][1][w](3)));
    }
    m.warnings = r.warnings;
    out.methods.push_back(std::move(m));
  }
  return out;
}

CaseBox box_of_case(const PreparedCase& pc) {
  const auto& f = pc.floating;
  const double L = f.length_overall, B = f.breadth_overall, T = pc.case_file.loading.draft;
  if (pc.case_file.loading.trim != 0.0)
    throw InputError(pc.case_file.path.string(), "loading.trim_deg", "the barge closed forms take an even-keel barge (trim 0)");
  if (std::abs(pc.from_mesh.volume - L * B * T) > 1e-3 * L * B * T)
    throw InputError(pc.hull.source, "",
                     fmt::format("the hull is not a box: it displaces {:.6g} m3, its bounding box L B T = {:.6g} m3",
                                 pc.from_mesh.volume, L * B * T));
  CaseBox box;
  box.particulars.length = L;
  box.particulars.breadth = B;
  box.particulars.draft = T;
  box.particulars.depth = f.depth;
  box.particulars.kg = pc.case_file.loading.kg;
  box.particulars.roll_gyration =
      pc.case_file.loading.gyration.roll > 0.0 ? pc.case_file.loading.gyration.roll : std::nan("");
  // The closed forms are deep water (barge.hpp): only the case's water density and g carry over.
  box.environment.rho = pc.case_file.environment.rho;
  box.environment.g = pc.case_file.environment.g;
  return box;
}

}  // namespace seastrip::workflow
