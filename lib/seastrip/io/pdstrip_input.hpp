#pragma once
// PDStrip input for the hull and case seastrip ran, so a user can run PDStrip
// (Soeding & Bertram's public-domain strip method, docs/references.md#pdstrip)
// as written, on the ship seastrip saw, and compare. Three files:
//
// pdstrip.off, the offset file (read with list-directed input):
//   nse sym tg                 number of sections, f (full sections), draft
//   x nof ngap                 per section, ngap = 0
//   y(1..nof) z(1..nof)        the wetted contour from the starboard waterline point
//                              down round the keel to the port waterline point
//                              (y to port, z up from the lowest point of the hull,
//                              so the waterline is at z = draft, pdstrip.inp's zwl)
// With PdstripOptions::half_sections, sym = t and the port half from the keel
// point on y = 0 up to the waterline point, as PDStrip's 2006-2013 revisions
// also took (its 2014 revision stops on them: its discretisation test closes
// every section between its first and last point, which must both be on the
// waterline).
//
// Where the sections are: PDStrip integrates over x between its first and
// last section, each section weighted by half the distance between its
// neighbours (the trapezoidal rule). Sections at seastrip's strip centres
// alone would leave half a strip off at each end. So the sections are the
// wetted strips' sections at their centres, and the first and last of them
// once more at the aft and fore ends of the wetted length: with equal strips
// PDStrip's trapezoid over these sections is seastrip's strip sum exactly
// (sum of A dx), the same volume, centre of buoyancy and waterplane moments.
//
// PDStrip solves the sections at 52 frequencies up to omega^2 T / g = 50 (T
// the draft) and stops ("Frequency too high") on a segment longer than about
// 51 / k there, about the draft: longer segments are halved first.
//
// PDStrip's section test (its "Unsuitable section discretisation" stop): the
// source of each contour segment, 1/20 of the segment length inside it from
// the segment's midpoint, must lie inside the section contour closed above the
// waterline, and outside the contour moved inwards by 1/9 of the local point
// spacing. A thin section (a fine bow, a Wigley hull's end) with long segments
// fails it, and so does a section whose keel is a V sharper than about 6 deg
// either side of the centreplane however fine its points (the inner contour
// crosses over near the keel: a Wigley hull's last strips). pdstrip_suitable
// checks it, and the writer subdivides the longest segments of a failing
// section (the contour unchanged) until it passes, within PDStrip's 100 points
// a section. A section that still fails is left out when it is at an end of
// the hull (the strips beyond the first and last section PDStrip takes), and
// the end section moves out by the left-out strips' volume over its area, so
// PDStrip's volume stays seastrip's; elsewhere it is an error naming the strip.
//
// pdstrip.inp follows the read statements of PDStrip's main program, one
// list-directed record each (a read statement starts a new record, so values
// that PDStrip reads with separate statements are on separate lines):
//   npres lsect ltrans lsign           0 t t f: no pressure points; section hydrodynamics and
//                                      transfer functions; no seaway statistics
//   title                              (read as 80 characters)
//   g rho zwl zbot zdrift              rho in t/m^3: PDStrip's units are t, m, s, kN
//   nmu wangl(1..nmu)                  section wave angles, deg
//   offsetfile
//   ls                                 f: no intersection forces
//   mass xg yg zg kxx^2 kyy^2 kzz^2 0 0 0   mass in t; inertia per unit mass about G
//   iab(1..nse)                        0: no flow separation
//   steepness maxheight                0 0: linear
//   nfin / nsail / nforce              0 / 0 / 0
//   rml xl yl zl cablelength           0 0 0 0 0: no suspended weight
//   nb                                 the case's motion points,
//   x y z (nb times)                   in a record of their own when nb > 0
//   nom wavelength(1..nom)             the case's frequencies as wavelengths (finite depth: its dispersion)
//   nv speed(1) ltrwet(1) ...          the case's speeds, transom not wetted (f)
//
// pdstrip-export.txt says in words what the files hold and what PDStrip cannot
// take from the case (the linear roll damping fraction, viscous roll damping,
// bilge keels, seastrip's surge model, the section method), the PDStrip ship's
// volume against seastrip's, and PDStrip's axes (its results are printed with
// y to starboard and z down).
//
// Section wave angles wangl are the headings folded into [-90, 90] deg; PDStrip
// adds mu = 180 - wangl itself. Both programs measure the direction of travel
// from +x towards port (PDStrip's incident wave exp(-ik(x cos mu - y' sin mu)),
// y' to starboard, is seastrip's exp(-ik(x cos beta + y sin beta))), 0 =
// following seas.

#include <filesystem>
#include <string>
#include <vector>

#include "seastrip/motion/seakeeping.hpp"

namespace seastrip::io {

// What the files need beyond the seakeeping input: the case's name (the
// title), where it came from (for error messages) and the body-frame z of the
// hull's lowest point (PDStrip's z is measured up from it).
struct PdstripShip {
  std::string name;
  std::string source;
  double z_keel = 0.0;
};

struct PdstripOptions {
  // sym = t: port halves of symmetric sections (PDStrip before its 2014 revision).
  bool half_sections = false;
  // The name pdstrip.inp gives for the offset file.
  std::string offsets_name = "pdstrip.off";
};

struct PdstripFiles {
  std::string offsets;  // the offset file
  std::string input;    // pdstrip.inp
  std::string notes;    // pdstrip-export.txt
  // What the files hold, for tests and the command's summary.
  std::vector<double> section_x;  // the written sections' x (body frame)
  std::size_t subdivided = 0;     // sections whose segments were subdivided for PDStrip's test
  std::vector<std::size_t> left_out;  // strips (0-based) whose sections PDStrip's test rejects, at the ends
  double pdstrip_volume = 0.0;    // trapezoid over the written sections [m^3]
  double strip_volume = 0.0;      // seastrip's sum of A dx [m^3]
};

// PDStrip's section test (see above) on a surface-piercing contour, points
// (y, z) in seastrip's sense (y to port, z up, any vertical datum) running from
// the starboard waterline point round the keel to the port waterline point, or
// a port half from the keel when `half` (tested with its mirror image, as
// PDStrip does). True when every source passes.
bool pdstrip_suitable(const std::vector<Point2>& contour, bool half = false);

// Throws InputError for a hull PDStrip's offset format cannot hold (a strip
// with several wetted pieces; an asymmetric one with half_sections) or beyond
// PDStrip's limits (100 sections, 100 points a section, 200 wavelengths, 50
// speeds, 200 motion points, 100 wave angles).
PdstripFiles pdstrip_files(const SeakeepingInput& input, const PdstripShip& ship, const PdstripOptions& options = {});

// Writes DIR/pdstrip.inp, DIR/pdstrip.off and DIR/pdstrip-export.txt together
// (the directory must exist; PDStrip reads pdstrip.inp from its working
// directory). Returns the paths.
std::vector<std::filesystem::path> write_pdstrip(const std::filesystem::path& directory, const SeakeepingInput& input,
                                                 const PdstripShip& ship, const PdstripOptions& options = {});

}  // namespace seastrip::io
