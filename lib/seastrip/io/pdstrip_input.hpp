#pragma once
// PDStrip input for the hull and case seastrip ran, so a user can run
// PDStrip (Soeding & Bertram's public-domain strip method) on exactly the
// sections seastrip saw and compare.
//
// The offset file is the format parse_pdstrip_offsets (offset_files.hpp)
// reads: `nse sym draft`, then per section `x nof ngap`, the y values, the z
// values; one section per strip at the strip's centre, the wetted port half
// from the keel point on y = 0 up to the waterline point (PDStrip requires
// the last point of a surface-piercing section on the waterline), z measured
// up from the lowest point of the hull, so the waterline is at z = draft
// (pdstrip.inp's zwl).
//
// pdstrip.inp follows the read statements of PDStrip's main program
// (pdstrip.f90, the 2006 Soeding/Bertram code), line by line:
//   npres lsect ltrans lsign            0 t t f: no pressure points, section hydrodynamics and
//                                       transfer functions, no seaway statistics
//   title
//   g rho zwl zbot zdrift nmu wangl(1..nmu) offsetfile
//   ls                                  f: no intersection forces
//   mass xg yg zg kxx^2 kyy^2 kzz^2 0 0 0   (inertia per unit mass about G, as PDStrip reads it)
//   iab(1..nse)                         0: no flow separation
//   steepness maxheight                 0 0: linear
//   nfin / nsail / nforce               0 / 0 / 0
//   rml xl yl zl cablelength            0 0 0 0 0: no suspended weight
//   nb [points]                         the case's motion points
//   nom wavelength(1..nom)              the case's frequencies as deep-water wavelengths 2 pi g / omega^2
//   nv speed(1) ltrwet(1) ...           the case's speeds, transom not wetted
// What could not be verified without PDStrip's manual: the sign convention of
// its wave angles relative to seastrip's beta (both measure the direction of
// travel from +x, 0 = following seas, as its encounter frequency
// omega - k U cos(mu) shows; the y sense was not checked), and that a
// bottom at -1e7 m is what PDStrip takes for deep water (it mirrors sources
// only for a bottom above 1e6 m in its internal frame). Section wave angles
// wangl are the headings folded into [-90, 90] deg (PDStrip adds mu = 180 - wangl itself).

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

struct PdstripFiles {
  std::string offsets;  // the offset file
  std::string input;    // pdstrip.inp
};

// `offsets_name` is the offset file's name as pdstrip.inp refers to it.
// Throws InputError for a hull PDStrip's symmetric offset format cannot hold
// (a strip with several or asymmetric wetted pieces) or beyond PDStrip's
// array limits (100 sections, 240 points a section, 200 wavelengths, 50 speeds).
PdstripFiles pdstrip_files(const SeakeepingInput& input, const PdstripShip& ship,
                           const std::string& offsets_name = "pdstrip.off");

// Writes DIR/pdstrip.inp and DIR/pdstrip.off together (the directory must
// exist; PDStrip reads pdstrip.inp from its working directory). Returns the paths.
std::vector<std::filesystem::path> write_pdstrip(const std::filesystem::path& directory, const SeakeepingInput& input,
                                                 const PdstripShip& ship);

}  // namespace seastrip::io
