#pragma once
// The wetted 2D geometry of one strip: what a section solver needs.
// Coordinates (y, z) in metres, y to port, z up from the calm waterline, so the
// wetted part has z <= 0.

#include <Eigen/Core>
#include <vector>

namespace seastrip {

using Point2 = Eigen::Vector2d;  // (y, z)

// One connected piece of wetted contour. For a piece that pierces the water
// surface, `points` runs from its starboard waterline point (z = 0) down round
// the keel to its port waterline point (counter-clockwise in the (y, z) plane,
// the body on the left); `closed` is false. A fully submerged loop (a pontoon, a
// detached bulb) is closed and counter-clockwise, first point not repeated.
struct WettedContour {
  std::vector<Point2> points;
  bool closed = false;
};

// Particulars of the wetted section, derived from its contours.
struct Section {
  std::vector<WettedContour> contours;

  double waterline_breadth = 0.0;  // B: summed length of the waterline chords [m]
  double draft = 0.0;              // T: depth of the lowest wetted point below the waterline [m]
  double area = 0.0;               // A: wetted cross-section area [m^2]
  double area_coefficient = 0.0;   // sigma = A / (B T); 0 for an empty section
  Point2 centroid = Point2::Zero();  // centroid of the wetted area (y, z)
  bool symmetric = false;          // mirror-symmetric about y = 0 (single piece through y = 0)

  bool empty() const noexcept { return contours.empty(); }
  // Several pieces (twin hulls, appendages, submerged loops): solvers that take a
  // single contour must know.
  bool multiple_contours() const noexcept { return contours.size() > 1; }

  // For a symmetric section, the port half from the keel point on the
  // centreplane (y = 0) up to the port waterline point; the form the half-circle,
  // Lewis and close-fit solvers take. Throws GeometryError otherwise.
  const std::vector<Point2>& port_half() const;

  // Set by make_section for a symmetric section.
  std::vector<Point2> port_half_points;
};

// Computes the particulars of a section from its contours (the constructor the
// slicer, the offset tables and `seastrip section --contour` share).
// `symmetry_tolerance` is absolute [m].
Section make_section(std::vector<WettedContour> contours, double symmetry_tolerance = 1e-6);

// A symmetric section from its port half (keel point on y = 0 to the waterline
// point at z = 0), mirrored to a full contour.
Section section_from_port_half(const std::vector<Point2>& port_half);

// A strip of the hull: its section at the strip centre and the length of hull it stands for.
struct Strip {
  double x = 0.0;       // strip centre [m]
  double length = 0.0;  // dx [m]
  Section section;
};

}  // namespace seastrip
