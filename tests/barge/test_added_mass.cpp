// DNV-RP-H103 Table A-1 rectangle coefficient and its two readings for heave
// (seed eq. 3.32-3.36).
#include <gtest/gtest.h>

#include <cmath>

#include "seastrip/barge/added_mass.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip {
namespace {

TEST(DnvRectangle, ReproducesTheTableAtItsNodes) {
  for (const auto& e : kDnvRectangleAddedMass) {
    const AddedMassCoefficient c = dnv_rectangle_added_mass_coefficient(e.a_over_b);
    EXPECT_NEAR(c.value, e.ca, 1e-12) << "a/b " << e.a_over_b;
    EXPECT_FALSE(c.extrapolated);
  }
}

TEST(DnvRectangle, MonotoneAndBetweenNeighboursInsideTheTable) {
  double previous = 1e9;
  const double lo = std::log(0.1), hi = std::log(10.0);
  for (int i = 0; i <= 2000; ++i) {
    const double ab = std::exp(lo + (hi - lo) * i / 2000.0);
    const double ca = dnv_rectangle_added_mass_coefficient(ab).value;
    EXPECT_LE(ca, previous + 1e-12) << "a/b " << ab;  // C_A falls as the rectangle flattens
    previous = ca;
  }
}

TEST(DnvRectangle, CloseToLinearInLogBetweenNodes) {
  // Linear in ln(a/b) by hand at a/b = 3.42875 (the image reading of the North
  // Sea barge, B/(2D) = 27.43/8): between 2 (1.36) and 5 (1.21),
  //   t = ln(3.42875/2)/ln(5/2) = 0.539049/0.916291 = 0.588294,
  //   C_A = 1.36 - 0.15 t = 1.271756.
  // The barycentric interpolant bends with the data, so it sits below that chord
  // of a convex curve; the leave-one-out check (added_mass.hpp) put linear
  // interpolation 1.4-2.2% off, so 1% around the chord is the test.
  const double ca = dnv_rectangle_added_mass_coefficient(3.42875).value;
  EXPECT_NEAR(ca, 1.271756, 0.01 * 1.271756);
  EXPECT_LT(ca, 1.271756);
  // Seed reading of the same barge, a/b = B/D = 6.8575: between 5 (1.21) and 10 (1.14),
  //   t = ln(6.8575/5)/ln 2 = 0.315905/0.693147 = 0.455755, C_A = 1.21 - 0.07 t = 1.178097.
  const double ca_seed = dnv_rectangle_added_mass_coefficient(6.8575).value;
  EXPECT_NEAR(ca_seed, 1.178097, 0.01 * 1.178097);
  EXPECT_LT(ca_seed, 1.178097);
}

TEST(DnvRectangle, ExtrapolatesFlaggedTowardsThePlate) {
  // a/b = 20: b/a = 0.05 is half way from the plate (1.00) to a/b = 10 (1.14): 1.07.
  const AddedMassCoefficient c = dnv_rectangle_added_mass_coefficient(20.0);
  EXPECT_NEAR(c.value, 1.07, 1e-12);
  EXPECT_TRUE(c.extrapolated);
  EXPECT_FALSE(c.warning.empty());
  // a/b = 1e9: t = b/a / 0.1 = 1e-8, C_A = 1 + 1e-8 * 0.14 = 1 + 1.4e-9
  EXPECT_NEAR(dnv_rectangle_added_mass_coefficient(1e9).value, 1.0 + 1.4e-9, 1e-12);
  const AddedMassCoefficient low = dnv_rectangle_added_mass_coefficient(0.05);
  EXPECT_DOUBLE_EQ(low.value, 2.23);
  EXPECT_TRUE(low.extrapolated);
  EXPECT_THROW(dnv_rectangle_added_mass_coefficient(0.0), Error);
  EXPECT_THROW(dnv_rectangle_added_mass_coefficient(-1.0), Error);
}

TEST(HeaveAddedMassReading, SeedVersusImage) {
  // B = 20, D = 5: seed reads a/b = B/D = 4, image a/b = B/(2D) = 2 -> C_A = 1.36 exactly.
  EXPECT_DOUBLE_EQ(heave_added_mass_coefficient(HeaveAddedMassModel::half_circle, 20, 5).value, 1.0);
  EXPECT_NEAR(heave_added_mass_coefficient(HeaveAddedMassModel::dnv_image, 20, 5).value, 1.36, 1e-12);
  const AddedMassCoefficient seed = heave_added_mass_coefficient(HeaveAddedMassModel::dnv_seed, 20, 5);
  EXPECT_DOUBLE_EQ(seed.a_over_b, 4.0);
  EXPECT_GT(seed.value, 1.21);  // between the nodes 5 (1.21) and 2 (1.36)
  EXPECT_LT(seed.value, 1.36);
  // The image (deeper) rectangle always has the larger coefficient.
  EXPECT_GT(heave_added_mass_coefficient(HeaveAddedMassModel::dnv_image, 27.43, 4).value,
            heave_added_mass_coefficient(HeaveAddedMassModel::dnv_seed, 27.43, 4).value);
}

}  // namespace
}  // namespace seastrip
