// The numerical options of the section methods, strip theory and the slicer:
// the defaults are valid, every value outside its range is refused by
// validate() with an OptionError naming the struct and the field, the engines
// refuse them at their entry (constructor), and settings() records what was
// used with the defaults resolved (core/numerics.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <variant>

#include "section_shapes.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/geometry/parametric.hpp"
#include "seastrip/geometry/slicer.hpp"
#include "seastrip/section/section_options.hpp"
#include "seastrip/strip/strip_theory.hpp"

namespace seastrip {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// The OptionError `validate` throws, with its struct and field checked; a
// failure if it throws none.
void expect_refused(const std::function<void()>& validate, const std::string& options, const std::string& field) {
  try {
    validate();
    ADD_FAILURE() << options << "::" << field << ": a bad value was accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.options(), options) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(options + "::" + field + ": expected", 0), 0u) << e.what();
  }
}

TEST(Options, DefaultsAreValid) {
  EXPECT_NO_THROW(CloseFitOptions{}.validate());
  EXPECT_NO_THROW(UrsellTasaiOptions{}.validate());
  EXPECT_NO_THROW(HalfCircleOptions{}.validate());
  EXPECT_NO_THROW(StripTheoryOptions{}.validate());
  EXPECT_NO_THROW(StripLayout{}.validate());
  // And the edges of the ranges are inside them.
  CloseFitOptions cf;
  cf.panels = 2;
  cf.lid_panels = 0;
  EXPECT_NO_THROW(cf.validate());
  cf.panels = 1000;
  cf.lid_panels = 1000;
  EXPECT_NO_THROW(cf.validate());
  UrsellTasaiOptions ut;
  ut.min_multipoles = ut.max_multipoles = 70;
  ut.step = 1;
  EXPECT_NO_THROW(ut.validate());
  StripTheoryOptions st;
  st.encounter_frequency_step = 0.0;
  st.transom_area_fraction = 0.0;
  st.surge_added_mass_fraction = 0.0;
  EXPECT_NO_THROW(st.validate());
  st.encounter_frequency_step = 0.1;
  st.surge_added_mass_fraction = 1.0;
  EXPECT_NO_THROW(st.validate());
}

TEST(Options, CloseFitBadValuesNameTheirField) {
  const auto refused = [](const std::function<void(CloseFitOptions&)>& set, const char* field) {
    CloseFitOptions o;
    set(o);
    expect_refused([&] { o.validate(); }, "CloseFitOptions", field);
  };
  refused([](auto& o) { o.panels = 1; }, "panels");
  refused([](auto& o) { o.panels = -32; }, "panels");
  refused([](auto& o) { o.panels = 1001; }, "panels");
  refused([](auto& o) { o.lid_panels = -2; }, "lid_panels");
  refused([](auto& o) { o.lid_panels = 1001; }, "lid_panels");
  refused([](auto& o) { o.corner_angle_deg = 0.0; }, "corner_angle_deg");
  refused([](auto& o) { o.corner_angle_deg = 180.0; }, "corner_angle_deg");
  refused([](auto& o) { o.corner_angle_deg = nan; }, "corner_angle_deg");
}

TEST(Options, UrsellTasaiBadValuesNameTheirField) {
  const auto refused = [](const std::function<void(UrsellTasaiOptions&)>& set, const char* field) {
    UrsellTasaiOptions o;
    set(o);
    expect_refused([&] { o.validate(); }, "UrsellTasaiOptions", field);
  };
  refused([](auto& o) { o.tolerance = 0.0; }, "tolerance");
  refused([](auto& o) { o.tolerance = 1.0; }, "tolerance");
  refused([](auto& o) { o.tolerance = nan; }, "tolerance");
  refused([](auto& o) { o.min_multipoles = 1; }, "min_multipoles");
  refused([](auto& o) { o.max_multipoles = 71; }, "max_multipoles");
  refused([](auto& o) { o.max_multipoles = 6; }, "max_multipoles");  // below min_multipoles = 8
  refused([](auto& o) { o.step = 0; }, "step");
}

TEST(Options, HalfCircleAndStripLayoutBadValuesNameTheirField) {
  for (double ca : {0.0, -1.0, nan, inf})
    expect_refused([&] { HalfCircleOptions{ca}.validate(); }, "HalfCircleOptions", "added_mass_coefficient");
  for (int count : {0, -3}) {
    StripLayout l;
    l.count = count;
    expect_refused([&] { l.validate(); }, "StripLayout", "count");
  }
}

TEST(Options, StripTheoryBadValuesNameTheirField) {
  const auto refused = [](const std::function<void(StripTheoryOptions&)>& set, const char* field) {
    StripTheoryOptions o;
    set(o);
    expect_refused([&] { o.validate(); }, "StripTheoryOptions", field);
  };
  refused([](auto& o) { o.min_encounter_frequency = 0.0; }, "min_encounter_frequency");
  refused([](auto& o) { o.min_encounter_frequency = -0.2; }, "min_encounter_frequency");
  refused([](auto& o) { o.min_encounter_frequency = inf; }, "min_encounter_frequency");
  refused([](auto& o) { o.transom_area_fraction = -0.01; }, "transom_area_fraction");
  refused([](auto& o) { o.transom_area_fraction = 1.0; }, "transom_area_fraction");
  refused([](auto& o) { o.surge_added_mass_fraction = -0.05; }, "surge_added_mass_fraction");
  refused([](auto& o) { o.surge_added_mass_fraction = 1.5; }, "surge_added_mass_fraction");
  refused([](auto& o) { o.encounter_frequency_step = -0.01; }, "encounter_frequency_step");
  refused([](auto& o) { o.encounter_frequency_step = 0.2; }, "encounter_frequency_step");
  refused([](auto& o) { o.encounter_frequency_step = nan; }, "encounter_frequency_step");
}

// Ten 2 m strips of rectangles B x 2 m from x = -10 to 10. `pointed`: the
// breadth grows linearly from zero at the aft end, so the extrapolated aft
// area is zero (no transom); else a prism, whose aft end is a wetted transom.
std::vector<Strip> strips(bool pointed) {
  std::vector<Strip> out;
  for (int i = 0; i < 10; ++i) {
    const double x = -9.0 + 2.0 * i;
    out.push_back({x, 2.0, closefit_test::rectangle(pointed ? 0.5 * (x + 10.0) : 8.0, 2.0)});
  }
  return out;
}

// The entries of a settings record by name; a failure for a missing one.
template <class T>
T setting(const NumericSettings& settings, const std::string& name) {
  for (const NumericSetting& s : settings)
    if (s.name == name) {
      const T* v = std::get_if<T>(&s.value);
      if (v) return *v;
      ADD_FAILURE() << name << " has another type";
      return T{};
    }
  ADD_FAILURE() << "no setting " << name;
  return T{};
}

TEST(Options, EnginesRefuseBadOptionsAtTheirEntry) {
  CloseFitOptions cf;
  cf.panels = 1;
  EXPECT_THROW(CloseFit{cf}, OptionError);
  SectionModelOptions so;
  so.close_fit = cf;
  EXPECT_THROW(make_section_model("closefit", so), OptionError);
  EXPECT_NO_THROW(make_section_model("lewis", so));  // close-fit's options are not lewis's
  UrsellTasaiOptions ut;
  ut.step = 0;
  EXPECT_THROW(LewisSectionModel{ut}, OptionError);
  EXPECT_THROW(HalfCircleSectionModel{HalfCircleOptions{-1.0}}, OptionError);

  const auto model = make_section_model("closefit");
  StripTheoryOptions st;
  st.encounter_frequency_step = 0.5;
  EXPECT_THROW(StripTheory(strips(false), *model, Environment{}, Eigen::Vector3d::Zero(), 1e5, st), OptionError);
  EXPECT_THROW(infinite_frequency_added_mass(strips(false), *model, Environment{}, Eigen::Vector3d::Zero(), 1e5, st),
               OptionError);
  StripLayout layout;
  layout.count = 0;
  EXPECT_THROW(MeshSlicer(box_barge(10.0, 4.0, 2.0)).strips(layout), OptionError);
}

TEST(Options, SectionSettingsAreTheOptionsUsed) {
  CloseFitOptions o;
  o.panels = 64;
  o.corner_angle_deg = 30.0;
  o.curvature_correction = false;
  const NumericSettings s = CloseFit(o).settings();
  EXPECT_EQ(setting<int>(s, "panels"), 64);
  EXPECT_EQ(setting<int>(s, "lid_panels"), 8);  // -1 resolved: max(3, 64/8)
  EXPECT_EQ(setting<int>(CloseFit().settings(), "lid_panels"), 4);   // max(3, 32/8)
  o.panels = 16;
  EXPECT_EQ(setting<int>(CloseFit(o).settings(), "lid_panels"), 3);  // max(3, 16/8)
  o.lid_panels = 5;
  EXPECT_EQ(setting<int>(CloseFit(o).settings(), "lid_panels"), 5);
  EXPECT_EQ(setting<double>(s, "corner_angle_deg"), 30.0);
  EXPECT_FALSE(setting<bool>(s, "curvature_correction"));
  EXPECT_TRUE(setting<bool>(s, "irregular_frequency_lid"));
  EXPECT_TRUE(setting<bool>(s, "use_symmetry"));
  // The panels the section got are those the record says.
  o.lid_panels = -1;
  o.panels = 64;
  const auto panelled = CloseFit(o).prepare(closefit_test::rectangle(8.0, 2.0));
  EXPECT_EQ(panelled->lid_panels(), 8);

  UrsellTasaiOptions ut;
  ut.tolerance = 1e-6;
  ut.extrapolate = false;
  const NumericSettings l = LewisSectionModel(ut).settings();
  EXPECT_EQ(setting<double>(l, "multipole_tolerance"), 1e-6);
  EXPECT_EQ(setting<int>(l, "min_multipoles"), 8);
  EXPECT_EQ(setting<int>(l, "max_multipoles"), 70);
  EXPECT_EQ(setting<int>(l, "multipole_step"), 2);
  EXPECT_FALSE(setting<bool>(l, "multipole_extrapolation"));
  EXPECT_EQ(setting<double>(HalfCircleSectionModel(HalfCircleOptions{1.36}).settings(), "heave_added_mass_coefficient"),
            1.36);
}

// transom: auto resolves per hull (a prism's end is a wetted transom, a
// pointed end is not); on and off force it; the record says which was used.
TEST(Options, TransomAutoOnOffAndTheRecord) {
  const auto model = make_section_model("closefit");
  const auto theory = [&](bool pointed, TransomTerms t) {
    StripTheoryOptions o;
    o.transom = t;
    o.min_encounter_frequency = 0.3;
    return std::make_unique<StripTheory>(strips(pointed), *model, Environment{}, Eigen::Vector3d::Zero(), 1e5, o);
  };
  EXPECT_TRUE(theory(false, TransomTerms::automatic)->has_transom());
  EXPECT_FALSE(theory(true, TransomTerms::automatic)->has_transom());
  EXPECT_TRUE(theory(true, TransomTerms::on)->has_transom());
  EXPECT_FALSE(theory(false, TransomTerms::off)->has_transom());
  EXPECT_EQ(setting<std::string>(theory(false, TransomTerms::automatic)->settings(), "transom"), "on");
  EXPECT_EQ(setting<std::string>(theory(true, TransomTerms::automatic)->settings(), "transom"), "off");
  EXPECT_EQ(setting<std::string>(theory(true, TransomTerms::on)->settings(), "transom"), "on");
  const NumericSettings s = theory(false, TransomTerms::off)->settings();
  EXPECT_EQ(setting<std::string>(s, "transom"), "off");
  EXPECT_EQ(setting<double>(s, "min_encounter_frequency"), 0.3);
  EXPECT_EQ(setting<double>(s, "transom_area_fraction"), 0.01);
  EXPECT_EQ(setting<double>(s, "surge_added_mass_fraction"), 0.05);
  EXPECT_EQ(setting<double>(s, "encounter_frequency_step"), 0.01);
  // The terms change the result at speed (the transom section of a prism is
  // not small): on and off differ in the speed-dependent damping.
  const RadiationMatrices with = theory(false, TransomTerms::on)->radiation(1.0, 3.0);
  const RadiationMatrices without = theory(false, TransomTerms::off)->radiation(1.0, 3.0);
  EXPECT_GT(std::abs(with.damping(2, 4) - without.damping(2, 4)), 1e-3 * std::abs(without.damping(2, 2)));
}

}  // namespace
}  // namespace seastrip
