#pragma once
// Heave added mass of a rectangular barge section in the seed report's closed
// form (seed §3.5.2):
//   a_z^2D = C_A rho pi B^2 / 8   per unit length            (seed eq. 3.32, 3.35)
//   a_z    = C_A rho pi B^2 L / 8                             (seed eq. 3.34, 3.36)
// with C_A = 1 for the half-circle section of diameter B, or C_A from the
// rectangle row of DNV-RP-H103 (2011) App. A Table A-1.

#include <array>
#include <string>
#include <string_view>

namespace seastrip {

// DNV-RP-H103 (2011), App. A, Table A-1, 'Rectangle' row: a 2D rectangle in
// unbounded fluid, half-side a perpendicular to the motion, half-side b along
// it, added mass per unit length C_A rho pi a^2. The values are as recalled in
// tests/data/rectangle_infinite_fluid_added_mass_CA.csv (not re-read
// from the RP); an independent constant-source panel computation in the same
// file agrees with every entry within 0.6%.
struct DnvRectangleEntry {
  double a_over_b;
  double ca;
};
inline constexpr std::array<DnvRectangleEntry, 7> kDnvRectangleAddedMass{{
    {0.1, 2.23}, {0.2, 1.98}, {0.5, 1.70}, {1.0, 1.51}, {2.0, 1.36}, {5.0, 1.21}, {10.0, 1.14}}};

struct AddedMassCoefficient {
  double value = 1.0;   // C_A
  double a_over_b = 0;  // where the table was read (0 for the half-circle)
  bool extrapolated = false;
  std::string warning;  // empty unless extrapolated
};

// C_A(a/b) from the table above.
// Inside 0.1 <= a/b <= 10: Floater-Hormann barycentric rational interpolation
// (Boost.Math, order 3) in ln(a/b). Why: the table is geometric in a/b, so
// ln(a/b) spaces the nodes evenly; and a leave-one-out test against the panel
// column of the reference file (drop a node, predict it from the other six)
// gave errors <= 0.10% for this interpolant, against 0.2-1.4% for PCHIP and
// 1.4-2.2% for linear-in-ln(a/b). It is monotone on the table (checked on a
// 2000-point grid in the tests), so it adds no wiggle the data do not have.
// a/b > 10: linear in b/a towards the flat-plate limit C_A(b/a -> 0) = 1
// (a plate of half-width a moving broadside has added mass rho pi a^2), flagged.
// a/b < 0.1: held at C_A(0.1), flagged (C_A grows without bound as a/b -> 0;
// a heaving barge section never gets there: D > 10 B in the seed's reading).
AddedMassCoefficient dnv_rectangle_added_mass_coefficient(double a_over_b);

// How the rectangle's DNV coefficient is read for the heave of a barge of
// breadth B and draft D (a = B/2 in both readings):
//  - half_circle: C_A = 1, the seed's first model (seed eq. 3.32-3.34).
//  - dnv_seed:    2a = B, 2b = D, so a/b = B/D (seed §3.5.2, text under eq. 3.36).
//                 The seed halves the table's rectangle B x D in unbounded fluid.
//  - dnv_image:   2a = B, 2b = 2D, so a/b = B/(2D). At high frequency the free
//                 surface condition is phi = 0, which is exactly what the rigid
//                 double body (the hull plus its mirror image above z = 0,
//                 a B x 2D rectangle) heaving in unbounded fluid satisfies:
//                 its potential is odd in z. Half the double body's added mass
//                 is then the a33(omega -> infinity) of the real section. For
//                 a semicircle this gives rho pi R^2/2, the known exact value.
// The seed's reading is the default because this module reproduces the seed;
// the image reading is the one with a physical argument behind it.
enum class HeaveAddedMassModel { half_circle, dnv_seed, dnv_image };

std::string_view to_string(HeaveAddedMassModel model) noexcept;

AddedMassCoefficient heave_added_mass_coefficient(HeaveAddedMassModel model, double breadth,
                                                  double draft);

}  // namespace seastrip
