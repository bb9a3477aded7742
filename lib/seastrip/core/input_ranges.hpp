#pragma once
// The ranges every reader of user input (case files, command-line options)
// holds the numbers it is given to, so that no input can ask for what physics
// or memory cannot give: one place, so the case file and the CLI agree.
// Outside a range is an InputError naming the field and the range.

namespace seastrip::input_ranges {

// Wave frequency [rad/s]. Above 100 rad/s the deep-water wavelength
// 2 pi g / omega^2 is 6 mm: capillary waves, which no gravity-wave theory
// here describes (surface tension dominates below about 1.7 cm). Below
// 0.001 rad/s the period is 1.7 h and the wavelength 62,000 km.
inline constexpr double min_omega = 1e-3;
inline constexpr double max_omega = 100.0;
// Wave heading [deg]: any direction, given once round either way.
inline constexpr double max_abs_heading_deg = 360.0;
// Forward speed [m/s]: 50 m/s is 97 knots, beyond any displacement ship
// (strip theory's speed terms are for Froude numbers below about 0.4).
inline constexpr double max_speed = 50.0;
// A length of the ship or of the sea (draft, KG, a point, a bilge keel, the
// depth) [m]: beyond 100 km a number is a wrong unit.
inline constexpr double max_length = 1e5;
// Mass [kg]: the largest ships displace 7e8 kg.
inline constexpr double max_mass = 1e12;
// Counts that size the run's memory: strips, frequencies, headings, speeds.
// 10,000 strips or frequencies is past any convergence study; the run's
// arrays grow as speeds x headings x frequencies.
inline constexpr int max_strips = 10000;
inline constexpr int max_frequencies = 10000;
inline constexpr int max_headings = 1000;
inline constexpr int max_speeds = 100;

}  // namespace seastrip::input_ranges
