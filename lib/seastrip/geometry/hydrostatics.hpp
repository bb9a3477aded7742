#pragma once
// Hydrostatics of a floating hull, two ways:
//  - from the mesh, exactly for the faceted surface, by the divergence theorem
//    over the wetted surface (the waterplane closing it adds nothing to
//    integrands that vanish at z = 0);
//  - from the strips, by the midpoint rule over the length.
// Both reduce to the same volume and waterplane integrals, which one function
// turns into the hydrostatic particulars and the 6x6 stiffness about G.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "seastrip/core/environment.hpp"
#include "seastrip/geometry/hull.hpp"
#include "seastrip/geometry/section.hpp"

namespace seastrip {

// Integrals over the displaced volume V and the waterplane area A_wp, in the body frame.
struct HydrostaticIntegrals {
  double volume = 0.0;                                   // V [m^3]
  Eigen::Vector3d volume_moment = Eigen::Vector3d::Zero();  // int (x, y, z) dV [m^4]
  double waterplane_area = 0.0;                          // A_wp [m^2]
  double waterplane_x = 0.0, waterplane_y = 0.0;         // int x dA, int y dA [m^3]
  double waterplane_xx = 0.0, waterplane_yy = 0.0, waterplane_xy = 0.0;  // int x^2, y^2, xy dA [m^4]
};

HydrostaticIntegrals integrate_wetted_mesh(const TriangleMesh& body_mesh);
HydrostaticIntegrals integrate_strips(const std::vector<Strip>& strips);

struct Hydrostatics {
  double volume = 0.0;             // displaced volume [m^3]
  double displacement_mass = 0.0;  // rho V [kg]
  double mass = 0.0;               // the mass used for G's restoring terms [kg]
  Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();  // body frame [m]
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();   // body frame [m]
  double lcb = 0.0;                // x of B [m]
  double lcf = 0.0;                // x of the centre of flotation [m]
  double kb = 0.0;                 // B above the keel [m]
  double kg = 0.0;                 // G above the keel [m]
  double waterplane_area = 0.0;    // [m^2]
  double transverse_inertia = 0.0;   // I_T of the waterplane about the x-parallel axis through F [m^4]
  double longitudinal_inertia = 0.0; // I_L about the y-parallel axis through F [m^4]
  double bmt = 0.0, bml = 0.0;     // metacentric radii I/V [m]
  double gmt = 0.0, gml = 0.0;     // metacentric heights KB + BM - KG [m]
  Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();  // about G [N/m, N, N m]
  std::vector<std::string> warnings;  // e.g. given mass and displacement disagree
};

// The centre of gravity from the loading condition: z from KG above the keel,
// x from lcg or the LCB, y = 0.
Hydrostatics evaluate_hydrostatics(const HydrostaticIntegrals& integrals, const LoadingCondition& loading,
                                   double z_keel, const Environment& env);

}  // namespace seastrip
