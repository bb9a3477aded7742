// Capytaine-compatible netCDF files; layout in netcdf.hpp.
#include "seastrip/io/netcdf.hpp"

#include <netcdf.h>

#include <array>
#include <complex>
#include <fmt/format.h>
#include <random>
#include <string>
#include <system_error>
#include <variant>

#include "seastrip/core/error.hpp"
#include "seastrip/io/staged_files.hpp"

namespace seastrip::io {
namespace {

namespace fs = std::filesystem;

// One open netCDF dataset; closed (and so flushed) by close() or, on an
// exception, by the destructor. Every call goes through check(), which turns a
// netCDF status into an InputError naming the target file.
class Dataset {
 public:
  Dataset(const fs::path& tmp, std::string target) : target_(std::move(target)) {
    check(nc_create(tmp.c_str(), NC_NETCDF4 | NC_CLOBBER, &id_), "create");
    open_ = true;
  }
  ~Dataset() {
    if (open_) nc_close(id_);
  }
  Dataset(const Dataset&) = delete;
  Dataset& operator=(const Dataset&) = delete;

  void check(int status, const char* what) const {
    if (status != NC_NOERR) throw InputError(target_, "", fmt::format("netCDF {}: {}", what, nc_strerror(status)));
  }
  int dim(const char* name, std::size_t n) {
    int d = 0;
    check(nc_def_dim(id_, name, n, &d), name);
    return d;
  }
  int var(const char* name, nc_type type, std::vector<int> dims) {
    int v = 0;
    check(nc_def_var(id_, name, type, static_cast<int>(dims.size()), dims.data(), &v), name);
    return v;
  }
  void text(int var, const char* name, const std::string& value) {
    check(nc_put_att_text(id_, var, name, value.size(), value.c_str()), name);
  }
  void put(int var, const std::vector<double>& values) { check(nc_put_var_double(id_, var, values.data()), "put"); }
  void put(int var, double value) { check(nc_put_var_double(id_, var, &value), "put"); }
  void put_strings(int var, const std::vector<const char*>& values) {
    std::vector<const char*> v = values;
    check(nc_put_var_string(id_, var, v.data()), "put strings");
  }
  void end_definitions() { check(nc_enddef(id_), "enddef"); }
  void close() {
    open_ = false;
    check(nc_close(id_), "close");
  }
  int id() const { return id_; }

 private:
  int id_ = -1;
  bool open_ = false;
  std::string target_;
};

// Real and imaginary parts of e^{-i omega t} amplitudes, complex dim first
// (Capytaine's separate_complex_values): [re|im][omega][beta][dof].
std::vector<double> conjugated(const std::vector<std::vector<Vector6cd>>& x, std::size_t nw, std::size_t nb) {
  std::vector<double> out(2 * nw * nb * 6);
  for (std::size_t w = 0; w < nw; ++w)
    for (std::size_t b = 0; b < nb; ++b)
      for (std::size_t i = 0; i < 6; ++i) {
        const std::complex<double> c = std::conj(x[b][w](static_cast<Eigen::Index>(i)));
        out[((0 * nw + w) * nb + b) * 6 + i] = c.real();
        out[((1 * nw + w) * nb + b) * 6 + i] = c.imag();
      }
  return out;
}

// [influenced i][radiating j] = m(i, j)
std::vector<double> row_major(const Matrix6d& m) {
  std::vector<double> out(36);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) out[static_cast<std::size_t>(6 * i + j)] = m(i, j);
  return out;
}

void write_one(const fs::path& tmp, const fs::path& target, const HydroDatabase& db, std::size_t s) {
  const std::size_t nw = db.omega.size(), nb = db.headings.size();
  const bool zero_speed = db.speeds[s] == 0.0;
  Dataset f(tmp, target.string());
  const int d_omega = f.dim("omega", nw), d_beta = f.dim("wave_direction", nb), d_rad = f.dim("radiating_dof", 6),
            d_inf = f.dim("influenced_dof", 6), d_complex = f.dim("complex", 2);
  const int v_omega = f.var("omega", NC_DOUBLE, {d_omega});
  f.text(v_omega, "long_name", "Radial frequency");
  f.text(v_omega, "units", "rad/s");
  const int v_beta = f.var("wave_direction", NC_DOUBLE, {d_beta});
  f.text(v_beta, "long_name", "Wave direction");
  f.text(v_beta, "units", "rad");
  const int v_rad = f.var("radiating_dof", NC_STRING, {d_rad});
  f.text(v_rad, "long_name", "Radiating DOF");
  const int v_inf = f.var("influenced_dof", NC_STRING, {d_inf});
  f.text(v_inf, "long_name", "Influenced DOF");
  const int v_complex = f.var("complex", NC_STRING, {d_complex});
  const std::string scalars = "g rho water_depth forward_speed";
  std::array<int, 4> v_scalar{};
  const std::array<const char*, 4> scalar_names{"g", "rho", "water_depth", "forward_speed"};
  const std::array<const char*, 4> scalar_units{"m/s^2", "kg/m^3", "m", "m/s"};
  for (std::size_t k = 0; k < 4; ++k) {
    v_scalar[k] = f.var(scalar_names[k], NC_DOUBLE, {});
    f.text(v_scalar[k], "units", scalar_units[k]);
  }

  auto data = [&](const char* name, std::vector<int> dims, const char* long_name, const char* units) {
    const int v = f.var(name, NC_DOUBLE, std::move(dims));
    f.text(v, "long_name", long_name);
    f.text(v, "units", units);
    f.text(v, "coordinates", scalars);
    return v;
  };
  // Units of the rotational entries differ (kg m, kg m^2...); the attribute gives the translational ones.
  const int v_a = data("added_mass", {d_omega, d_rad, d_inf}, "Added mass", "kg");
  const int v_b = data("radiation_damping", {d_omega, d_rad, d_inf}, "Radiation damping", "kg/s");
  const std::vector<int> wave_dims{d_complex, d_omega, d_beta, d_inf};
  const int v_fk = data("Froude_Krylov_force", wave_dims, "Froude Krylov force", "N/m");
  const int v_diff = data("diffraction_force", wave_dims, "Diffraction force", "N/m");
  const int v_exc = data("excitation_force", wave_dims, "Excitation force", "N/m");
  const int v_c = data("hydrostatic_stiffness", {d_inf, d_rad}, "Hydrostatic stiffness", "N/m");
  const int v_m = data("inertia_matrix", {d_inf, d_rad}, "Inertia matrix", "kg");
  const int v_rao = data("seastrip_rao", {d_complex, d_omega, d_beta, d_rad},
                         "seastrip motion RAO at G per unit wave amplitude", "m/m");
  const int v_we = data("seastrip_encounter_omega", {d_omega, d_beta}, "seastrip encounter frequency", "rad/s");
  const int v_extra = data("seastrip_extra_damping", {d_inf, d_rad}, "seastrip linear viscous damping added to B", "kg/s");
  int v_ainf = -1;
  if (zero_speed && db.added_mass_infinite_frequency)
    v_ainf = data("seastrip_added_mass_infinite_frequency", {d_rad, d_inf},
                  "seastrip infinite-frequency added mass (strip integral of the section limit)", "kg");

  const bool sectional = zero_speed && db.sectional && !db.sectional->x.empty();
  int v_x = -1, v_dx = -1;
  std::array<int, 12> v_sec{};
  // a23, b23, a34, b34: the couplings of asymmetric sections (zero for symmetric ones).
  const std::array<const char*, 12> sec_names{"section_a22", "section_b22", "section_a33", "section_b33",
                                              "section_a44", "section_b44", "section_a24", "section_b24",
                                              "section_a23", "section_b23", "section_a34", "section_b34"};
  const std::array<const char*, 12> sec_units{"kg/m", "kg/(m s)", "kg/m", "kg/(m s)", "kg m", "kg m/s",
                                              "kg",   "kg/s",     "kg/m", "kg/(m s)", "kg",   "kg/s"};
  if (sectional) {
    const int d_x = f.dim("section_x", db.sectional->x.size());
    v_x = f.var("section_x", NC_DOUBLE, {d_x});
    f.text(v_x, "long_name", "seastrip strip centre x (body frame)");
    f.text(v_x, "units", "m");
    v_dx = data("section_dx", {d_x}, "seastrip strip length", "m");
    for (std::size_t k = 0; k < sec_names.size(); ++k)
      v_sec[k] = data(sec_names[k], {d_omega, d_x}, "seastrip sectional coefficient about the waterline point", sec_units[k]);
  }

  f.text(NC_GLOBAL, "title", fmt::format("seastrip strip-theory results: {}", db.case_name));
  f.text(NC_GLOBAL, "source", "seastrip (strip theory, Salvesen-Tuck-Faltinsen 1970)");
  f.text(NC_GLOBAL, "seastrip_case", db.case_name);
  f.text(NC_GLOBAL, "seastrip_method", db.method);
  f.text(NC_GLOBAL, "seastrip_phase_convention",
         "complex amplitudes for exp(-i omega t) as Capytaine's (seastrip's exp(+i omega t) values conjugated)");
  f.text(NC_GLOBAL, "seastrip_reference_point",
         "matrices and RAOs about G; G in the body frame (origin mid-length on the waterline, x forward, y to port, "
         "z up) is seastrip_reference_point_xyz");
  const double g_xyz[3] = {db.reference_point.x(), db.reference_point.y(), db.reference_point.z()};
  f.check(nc_put_att_double(f.id(), NC_GLOBAL, "seastrip_reference_point_xyz", NC_DOUBLE, 3, g_xyz), "attribute");
  const int strips = static_cast<int>(db.strip_count);
  f.check(nc_put_att_int(f.id(), NC_GLOBAL, "seastrip_strips", NC_INT, 1, &strips), "attribute");
  // The run's numerical settings, one attribute each, typed (netCDF has no
  // boolean: true and false as text).
  for (const NumericSetting& setting : db.numerics) {
    const std::string name = "seastrip_numerics_" + setting.name;
    if (const bool* b = std::get_if<bool>(&setting.value)) {
      f.text(NC_GLOBAL, name.c_str(), *b ? "true" : "false");
    } else if (const int* i = std::get_if<int>(&setting.value)) {
      f.check(nc_put_att_int(f.id(), NC_GLOBAL, name.c_str(), NC_INT, 1, i), "attribute");
    } else if (const double* d = std::get_if<double>(&setting.value)) {
      f.check(nc_put_att_double(f.id(), NC_GLOBAL, name.c_str(), NC_DOUBLE, 1, d), "attribute");
    } else {
      f.text(NC_GLOBAL, name.c_str(), std::get<std::string>(setting.value));
    }
  }
  f.end_definitions();

  f.put(v_omega, db.omega);
  f.put(v_beta, db.headings);
  std::vector<const char*> labels;
  for (const auto& l : kDofLabels) labels.push_back(l.data());
  f.put_strings(v_rad, labels);
  f.put_strings(v_inf, labels);
  f.put_strings(v_complex, {"re", "im"});
  f.put(v_scalar[0], db.environment.g);
  f.put(v_scalar[1], db.environment.rho);
  f.put(v_scalar[2], db.environment.depth);
  f.put(v_scalar[3], db.speeds[s]);

  std::vector<double> a(nw * 36), b(nw * 36);
  for (std::size_t w = 0; w < nw; ++w)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        const std::size_t k = w * 36 + static_cast<std::size_t>(6 * j + i);  // [omega][radiating j][influenced i]
        a[k] = db.added_mass[s][w](i, j);
        b[k] = db.damping[s][w](i, j);
      }
  f.put(v_a, a);
  f.put(v_b, b);
  f.put(v_fk, conjugated(db.froude_krylov[s], nw, nb));
  f.put(v_diff, conjugated(db.diffraction[s], nw, nb));
  f.put(v_exc, conjugated(db.excitation[s], nw, nb));
  f.put(v_rao, conjugated(db.rao[s], nw, nb));
  f.put(v_c, row_major(db.stiffness));
  f.put(v_m, row_major(db.mass_matrix));
  f.put(v_extra, row_major(db.extra_damping));
  if (v_ainf >= 0) f.put(v_ainf, row_major(db.added_mass_infinite_frequency->transpose()));
  std::vector<double> we(nw * nb);
  for (std::size_t w = 0; w < nw; ++w)
    for (std::size_t k = 0; k < nb; ++k) we[w * nb + k] = db.encounter_frequency[s][k][w];
  f.put(v_we, we);
  if (sectional) {
    const SectionalTable& t = *db.sectional;
    f.put(v_x, t.x);
    f.put(v_dx, t.length);
    const std::size_t nx = t.x.size();
    std::array<std::vector<double>, 12> c;
    for (auto& v : c) v.resize(nw * nx);
    for (std::size_t w = 0; w < nw; ++w)
      for (std::size_t x = 0; x < nx; ++x) {
        const SectionCoefficients& q = t.coefficients[w][x];
        const std::array<double, 12> vals{q.a22, q.b22, q.a33, q.b33, q.a44, q.b44,
                                          q.a24, q.b24, q.a23, q.b23, q.a34, q.b34};
        for (std::size_t k = 0; k < vals.size(); ++k) c[k][w * nx + x] = vals[k];
      }
    for (std::size_t k = 0; k < c.size(); ++k) f.put(v_sec[k], c[k]);
  }
  f.close();
}

}  // namespace

fs::path netcdf_path(const fs::path& path, const HydroDatabase& db, std::size_t speed) {
  if (db.speeds.size() <= 1) return path;
  fs::path p = path;
  const std::string ext = p.has_extension() ? p.extension().string() : std::string(".nc");
  p.replace_extension();
  p += fmt::format("_U{:g}{}", db.speeds.at(speed), ext);
  return p;
}

std::vector<fs::path> write_netcdf(const fs::path& path, const HydroDatabase& db) {
  if (db.speeds.empty() || db.omega.empty() || db.headings.empty())
    throw InputError(path.string(), "", "nothing to write: the run has no speed, frequency or heading");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path.string(), "", "cannot write: it is a directory");
  StagedFiles files;
  for (std::size_t s = 0; s < db.speeds.size(); ++s) {
    const fs::path target = netcdf_path(path, db, s);
    check_output_path(target);
    write_one(files.stage_path(target), target, db, s);
  }
  return files.commit();
}

}  // namespace seastrip::io
