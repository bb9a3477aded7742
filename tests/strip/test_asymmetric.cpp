// Strip theory on a prism of asymmetric sections (a heeled-looking box with one
// round bilge): the sway-heave and heave-roll couplings of the sections
// (close-fit's full-contour solve) reach the 6x6 matrices about G with the
// lever arms of E^T c E, and a mirrored hull flips exactly those terms.

#include <gtest/gtest.h>

#include <cmath>

#include "section_shapes.hpp"
#include "seastrip/section/section_model.hpp"
#include "seastrip/strip/strip_theory.hpp"

namespace seastrip {
namespace {

using closefit_test::skew_section;  // tests/support: the section tests' asymmetric shape

// Ten 2 m strips from x = -10 to 10; G at x = 1, z = 0.5 above the waterline.
std::vector<Strip> prism(bool mirrored) {
  std::vector<Strip> strips;
  for (int i = 0; i < 10; ++i) strips.push_back({-9.0 + 2.0 * i, 2.0, skew_section(mirrored)});
  return strips;
}

TEST(AsymmetricSections, CouplingsReachTheShipAboutG) {
  const Environment env;
  const auto model = make_section_model("closefit");
  const Eigen::Vector3d g(1.0, 0.0, 0.5);
  StripTheoryOptions o;
  o.transom = TransomTerms::off;  // a prism's ends are not a transom question here
  const StripTheory st(prism(false), *model, env, g, 4.0e4, o);
  // Ten equal sections: one 2D problem, shared by all strips.
  EXPECT_EQ(st.distinct_section_count(), 1u);
  const double omega = 1.8;
  const RadiationMatrices r = st.radiation(omega, 0.0);
  const SectionCoefficients c = model->solve(skew_section(false), omega, env)->coefficients();
  ASSERT_GT(std::abs(c.a23), 1e-3 * c.a33);
  ASSERT_GT(std::abs(c.a34), 1e-3 * c.a44);
  // Moments of the strips about G: sum dx = 20, sum xi dx = -20 (xi = x - 1),
  // sum (xi^2 + dx^2/12) dx = 20 (33 + 1) + 20 / 3.
  const double m0 = 20.0, m1 = -20.0, m2 = 20.0 * 34.0 + 20.0 / 3.0;
  const double c34 = c.a34 + g.z() * c.a23;
  const double scale = std::abs(r.added_mass(2, 2));
  const Matrix6d& A = r.added_mass;
  EXPECT_NEAR(A(1, 2), c.a23 * m0, 1e-9 * scale);
  EXPECT_NEAR(A(1, 4), -c.a23 * m1, 1e-9 * scale);
  EXPECT_NEAR(A(5, 2), c.a23 * m1, 1e-9 * scale);
  EXPECT_NEAR(A(5, 4), -c.a23 * m2, 1e-9 * scale * m2 / m0);
  EXPECT_NEAR(A(2, 3), c34 * m0, 1e-9 * scale);
  EXPECT_NEAR(A(4, 3), -c34 * m1, 1e-9 * scale);
  EXPECT_NEAR(r.damping(1, 2), c.b23 * m0, 1e-9 * std::abs(r.damping(2, 2)));
  // Reciprocity survives: A and B symmetric at zero speed.
  EXPECT_NEAR((A - A.transpose()).cwiseAbs().maxCoeff(), 0.0, 1e-12 * A.cwiseAbs().maxCoeff());
  EXPECT_NEAR((r.damping - r.damping.transpose()).cwiseAbs().maxCoeff(), 0.0,
              1e-12 * r.damping.cwiseAbs().maxCoeff());

  // The mirror image: the sway, roll and yaw rows change sign against heave
  // and pitch; everything else is unchanged (to close-fit's mirror accuracy,
  // 1e-6 in tests/section).
  const StripTheory mirrored(prism(true), *model, env, g, 4.0e4, o);
  const Matrix6d Am = mirrored.radiation(omega, 0.0).added_mass;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const bool odd_i = i == 1 || i == 3 || i == 5, odd_j = j == 1 || j == 3 || j == 5;
      const double sign = odd_i == odd_j ? 1.0 : -1.0;
      EXPECT_NEAR(Am(i, j), sign * A(i, j), 1e-6 * A.cwiseAbs().maxCoeff()) << i << ", " << j;
    }
}

}  // namespace
}  // namespace seastrip
