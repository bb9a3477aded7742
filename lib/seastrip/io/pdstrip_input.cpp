// PDStrip offset file and pdstrip.inp; formats in pdstrip_input.hpp.
#include "seastrip/io/pdstrip_input.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <set>

#include "seastrip/core/error.hpp"
#include "seastrip/io/staged_files.hpp"
#include "seastrip/io/database.hpp"

namespace seastrip::io {
namespace {

// Ten significant digits, and the same text for the same number, so the last
// offset z and zwl compare equal in PDStrip (it checks them for equality).
std::string num(double v) { return fmt::format("{:.10g}", v); }

constexpr double deg = 180.0 / std::numbers::pi;

}  // namespace

PdstripFiles pdstrip_files(const SeakeepingInput& input, const PdstripShip& ship, const std::string& offsets_name) {
  const std::string& where = ship.source;
  const auto& strips = input.strips;
  // PDStrip's array limits (nsemax, nofmax, nomma, nvmax, nmumax, nbmax in pdstrip.f90).
  if (strips.size() > 100)
    throw InputError(where, "analysis.strips", fmt::format("PDStrip takes at most 100 sections, the case has {} strips", strips.size()));
  if (input.omega.size() > 200)
    throw InputError(where, "analysis.omega", fmt::format("PDStrip takes at most 200 wavelengths, the case has {}", input.omega.size()));
  if (input.speeds.size() > 50)
    throw InputError(where, "analysis.speeds", fmt::format("PDStrip takes at most 50 speeds, the case has {}", input.speeds.size()));
  if (input.points.size() > 200)
    throw InputError(where, "points", "PDStrip takes at most 200 motion points");

  const double z_base = ship.z_keel;  // body-frame z of the hull's lowest point
  const double draft = -z_base;
  PdstripFiles f;
  std::size_t written = 0;
  std::string sections;
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const Section& s = strips[i].section;
    if (s.empty()) continue;  // a strip above the water has no wetted section to give
    if (s.multiple_contours() || !s.symmetric)
      throw InputError(where, fmt::format("strip {} (x = {:.4g} m)", i + 1, strips[i].x),
                       "PDStrip export writes symmetric single-piece sections only; this strip's wetted section is "
                       "asymmetric or in several pieces");
    const auto& half = s.port_half();
    if (half.size() > 240)
      throw InputError(where, fmt::format("strip {}", i + 1), "more than PDStrip's 240 points on a section");
    sections += fmt::format("{} {} 0\n", num(strips[i].x), half.size());
    for (const Point2& p : half) sections += fmt::format(" {}", num(std::abs(p.x())));
    sections += "\n";
    for (const Point2& p : half) sections += fmt::format(" {}", num(p.y() - z_base));
    sections += "\n";
    ++written;
  }
  if (written < 2) throw InputError(where, "", "PDStrip needs at least two wetted sections");
  f.offsets = fmt::format("{} t {}\n", written, num(draft)) + sections;

  std::string& in = f.input;
  in += "0 t t f\n";
  std::string title = ship.name.empty() ? std::string("seastrip case") : ship.name;
  title = fmt::format("{} (from seastrip export)", title).substr(0, 80);
  in += title + "\n";
  // Section wave angles: each heading folded into [-90, 90] deg.
  std::set<double> angles;
  for (double b : input.headings) {
    double a = std::remainder(b * deg, 360.0);  // (-180, 180]
    if (a > 90.0) a = 180.0 - a;
    if (a < -90.0) a = -180.0 - a;
    angles.insert(std::round(a * 1e6) / 1e6);
  }
  const double zbot = input.environment.deep_water() ? -1.0e7 : draft - input.environment.depth;
  in += fmt::format("{} {} {} {} {} {}", num(input.environment.g), num(input.environment.rho), num(draft), num(zbot), num(draft),
                    angles.size());
  for (double a : angles) in += fmt::format(" {}", num(a));
  in += fmt::format(" {}\n", offsets_name);
  in += "f\n";
  const Eigen::Vector3d& G = input.hydrostatics.centre_of_gravity;
  const RadiiOfGyration& k = input.gyration;
  in += fmt::format("{} {} {} {} {} {} {} 0 0 0\n", num(input.hydrostatics.mass), num(G.x()), num(G.y()), num(G.z() - z_base),
                    num(k.roll * k.roll), num(k.pitch * k.pitch), num(k.yaw * k.yaw));
  for (std::size_t i = 0; i < written; ++i) in += i == 0 ? "0" : " 0";
  in += "\n";
  in += "0 0\n0\n0\n0\n0 0 0 0 0\n";
  in += fmt::format("{}", input.points.size());
  for (const Eigen::Vector3d& p : input.points) in += fmt::format(" {} {} {}", num(p.x()), num(p.y()), num(p.z() - z_base));
  in += "\n";
  // Wavelengths for the case's frequencies, longest first as PDStrip's examples list them.
  std::vector<double> omega = input.omega;
  std::sort(omega.begin(), omega.end());
  in += fmt::format("{}", omega.size());
  for (double w : omega) in += fmt::format(" {}", num(2.0 * std::numbers::pi * input.environment.g / (w * w)));
  in += "\n";
  in += fmt::format("{}", input.speeds.size());
  for (double u : input.speeds) in += fmt::format(" {} f", num(u));
  in += "\n";
  return f;
}

std::vector<std::filesystem::path> write_pdstrip(const std::filesystem::path& directory, const SeakeepingInput& input,
                                                 const PdstripShip& ship) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec))
    throw InputError(directory.string(), "",
                     "pdstrip export writes pdstrip.inp and pdstrip.off into a directory, and this is not one");
  const PdstripFiles f = pdstrip_files(input, ship, "pdstrip.off");
  StagedFiles files;
  files.stage(directory / "pdstrip.inp", f.input);
  files.stage(directory / "pdstrip.off", f.offsets);
  return files.commit();
}

}  // namespace seastrip::io
