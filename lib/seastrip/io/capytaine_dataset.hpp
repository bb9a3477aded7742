#pragma once
// The hydrodynamic database of one speed as a labelled dataset laid out as
// Capytaine's (capytaine.assemble_dataset, with its complex values split as
// capytaine.io.xarray.separate_complex_values does for a file): what the
// netCDF export writes and what the Python package's `solve` returns.
//
//   dims        omega, wave_direction [rad], radiating_dof, influenced_dof
//               (labels Surge..Yaw), complex (labels re, im), body (the case's
//               name), space_coordinate (x, y, z)
//   variables   added_mass, radiation_damping         zero speed: (omega, radiating_dof, influenced_dof);
//                                                     at speed: (omega, wave_direction, radiating_dof,
//                                                     influenced_dof), at each wave's encounter frequency
//               Froude_Krylov_force, diffraction_force,
//               excitation_force                      (complex, omega, wave_direction, influenced_dof)
//               hydrostatic_stiffness, inertia_matrix (influenced_dof, radiating_dof)
//   coordinates g, rho, water_depth (inf for deep water), forward_speed (scalars);
//               period, freq, wavenumber, wavelength (omega);
//               encounter_omega, encounter_wave_direction (omega, wave_direction);
//               rotation_center, center_of_mass (body, space_coordinate): G
//
// so that Capytaine's impedance and RAO (capytaine.post_pro), which take
// encounter_omega when it is there, rebuild seastrip's RAO also at forward
// speed: Z = -omega_e^2 (M + A) - i omega_e (B + B_extra) + C, x = Z^-1 X, with
// B_extra = seastrip_extra_damping (+ seastrip_viscous_roll_damping in roll).
//
// added_mass[omega, j, i] is seastrip's A(i, j): the force in mode i (the
// influenced dof) due to motion of mode j (the radiating dof). A mixed
// translation/rotation array has no single unit: it carries `units_per_dof`
// (e.g. kg, kg m, kg m^2 for the blocks of A) instead of `units`.
//
// Phase: Capytaine writes complex amplitudes for e^{-i omega t}; seastrip's
// are for e^{+i omega t} with the same incident wave, so every complex value is
// conjugated, once, here (Re stays, Im changes sign). At speed the time
// factor is e^{i |omega_e| t} (the excitation of overtaking waves conjugated,
// docs/conventions.md "Encounter frequency"), so the same conjugation gives
// Capytaine's e^{-i omega_e t} with its positive encounter_omega.
//
// seastrip-only data under their own names: seastrip_rao (complex, omega,
// wave_direction, radiating_dof; conjugated like the forces),
// seastrip_encounter_omega (omega, wave_direction; signed, omega - k U cos beta),
// seastrip_extra_damping, seastrip_viscous_roll_damping (omega,
// wave_direction; with viscous roll damping only), seastrip_mean_drift_force
// (omega, wave_direction, seastrip_drift_dof: Surge, Sway, Yaw; per zeta_a^2,
// when the run has mean forces), seastrip_validity (omega, wave_direction;
// text: each point's validity flags, space-separated), seastrip_natural_period
// (seastrip_natural_mode: Heave, Roll, Pitch), and the zero-speed
// seastrip_added_mass_infinite_frequency and sectional coefficients
// section_a22 ... section_b34 (omega, section_x) with section_x and section_dx
// [m] (about the waterline point), the same in every speed's dataset so that
// datasets of several speeds concatenate. Global attributes: the case, method,
// phase convention, reference point, strips, the numerical settings
// (seastrip_numerics_*) and the run's warnings (seastrip_warnings, one per
// line).
//
// One speed per dataset, as Capytaine's forward_speed is a scalar of a
// dataset; a front end concatenates them along forward_speed.

#include <cstddef>

#include "seastrip/io/database.hpp"
#include "seastrip/io/labelled_dataset.hpp"

namespace seastrip::io {

// The dataset of the speed with index `speed` of `db`. Throws Error when the
// database is empty or the index out of range.
LabelledDataset capytaine_dataset(const HydroDatabase& db, std::size_t speed);

}  // namespace seastrip::io
