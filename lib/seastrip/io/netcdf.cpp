// Capytaine-compatible netCDF files; layout in netcdf.hpp.
#include "seastrip/io/netcdf.hpp"

#include <H5public.h>
#include <dlfcn.h>
#include <netcdf.h>

#include <algorithm>
#include <array>
#include <complex>
#include <cstring>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <random>
#include <string>
#include <system_error>
#include <variant>

#include "seastrip/core/error.hpp"
#include "seastrip/io/capytaine_dataset.hpp"
#include "seastrip/io/staged_files.hpp"

namespace seastrip::io {
namespace {

namespace fs = std::filesystem;

// One open netCDF dataset; closed (and so flushed) by close() or, on an
// exception, by the destructor. Every call goes through check(), which turns a
// netCDF status into an InputError naming the target file.
// netCDF's C library is opened when the first netCDF file is written, not
// linked: it brings some 40 libraries (HDF5, curl, TLS, Kerberos, LDAP, ...)
// whose loading and start-up took 18 of the 28 ms every seastrip process spent
// before main (docs/performance.md#cli-runs), in runs that never write netCDF.
// The functions are netcdf.h's own declarations (decltype), found by name in
// the library the build found (its SONAME, from CMake).
struct NetcdfLibrary {
  decltype(&::nc_create) create;
  decltype(&::nc_close) close;
  decltype(&::nc_strerror) strerror;
  decltype(&::nc_def_dim) def_dim;
  decltype(&::nc_def_var) def_var;
  decltype(&::nc_put_att_text) put_att_text;
  decltype(&::nc_put_att_double) put_att_double;
  decltype(&::nc_put_att_int) put_att_int;
  decltype(&::nc_put_var_double) put_var_double;
  decltype(&::nc_put_var_string) put_var_string;
  decltype(&::nc_enddef) enddef;
};

// HDF5 (netCDF-4's storage) closes every file still open from an atexit
// handler. A file whose final flush failed (a full disk: nc_close reports "HDF
// error") stays half-closed inside HDF5 1.10, and that handler then crashes in
// H5F__close_cb (SIGSEGV after the error has been reported and the temporary
// file removed; reproduced with a 512 kB tmpfs and the North Sea barge's 1 MB
// file). So HDF5 is told, before netCDF first opens it (right after the library
// is loaded), not to clean up at exit: every file this writer makes is closed
// explicitly, and one left open by a failure is a temporary that StagedFiles
// removes. H5dont_atexit fails harmlessly (and changes nothing) when HDF5 is
// already initialised, e.g. by another library in a Python process.
NetcdfLibrary load_netcdf() {
  constexpr const char* file = SEASTRIP_NETCDF_LIBRARY;
  void* lib = dlopen(file, RTLD_NOW | RTLD_LOCAL);
  if (!lib) throw Error(fmt::format("netCDF output needs the netCDF C library {}: {}", file, dlerror()));
  auto find = [&]<typename F>(F& f, const char* name) {
    void* p = dlsym(lib, name);  // the library's own symbols, then its dependencies' (HDF5)
    if (!p) throw Error(fmt::format("netCDF output: {} has no function {}", file, name));
    static_assert(sizeof(F) == sizeof(p));
    std::memcpy(&f, &p, sizeof(f));  // POSIX: an object pointer from dlsym holds a function's address
  };
  NetcdfLibrary nc{};
  find(nc.create, "nc_create");
  find(nc.close, "nc_close");
  find(nc.strerror, "nc_strerror");
  find(nc.def_dim, "nc_def_dim");
  find(nc.def_var, "nc_def_var");
  find(nc.put_att_text, "nc_put_att_text");
  find(nc.put_att_double, "nc_put_att_double");
  find(nc.put_att_int, "nc_put_att_int");
  find(nc.put_var_double, "nc_put_var_double");
  find(nc.put_var_string, "nc_put_var_string");
  find(nc.enddef, "nc_enddef");
  decltype(&::H5dont_atexit) dont_atexit = nullptr;
  find(dont_atexit, "H5dont_atexit");
  dont_atexit();
  return nc;
}

// Loaded once per process, at the first netCDF file (again after a failure).
const NetcdfLibrary& netcdf() {
  static const NetcdfLibrary nc = load_netcdf();
  return nc;
}

class Dataset {
 public:
  Dataset(const fs::path& tmp, std::string target) : target_(std::move(target)), directory_(tmp.parent_path()) {
    check(netcdf().create(tmp.c_str(), NC_NETCDF4 | NC_CLOBBER, &id_), "create");
    open_ = true;
  }
  ~Dataset() {
    if (open_) netcdf().close(id_);
  }
  Dataset(const Dataset&) = delete;
  Dataset& operator=(const Dataset&) = delete;

  void check(int status, const char* what) const {
    if (status == NC_NOERR) return;
    std::string message = fmt::format("netCDF {}: {}", what, netcdf().strerror(status));
    // A full disk shows only as "HDF error" (HDF5 does not pass errno up): say
    // what is left on the device, the usual cause.
    std::error_code ec;
    const fs::space_info space = fs::space(directory_.empty() ? fs::path(".") : directory_, ec);
    if (status == NC_EHDFERR && !ec && space.available < (std::uintmax_t{16} << 20))
      message += fmt::format(" (the device has {} kB free: is it full?)", space.available / 1024);
    throw InputError(target_, "", message);
  }
  int dim(const char* name, std::size_t n) {
    int d = 0;
    check(netcdf().def_dim(id_, name, n, &d), name);
    return d;
  }
  int var(const char* name, nc_type type, std::vector<int> dims) {
    int v = 0;
    check(netcdf().def_var(id_, name, type, static_cast<int>(dims.size()), dims.data(), &v), name);
    return v;
  }
  void text(int var, const char* name, const std::string& value) {
    check(netcdf().put_att_text(id_, var, name, value.size(), value.c_str()), name);
  }
  void put(int var, const std::vector<double>& values) { check(netcdf().put_var_double(id_, var, values.data()), "put"); }
  void put_strings(int var, const std::vector<const char*>& values) {
    std::vector<const char*> v = values;
    check(netcdf().put_var_string(id_, var, v.data()), "put strings");
  }
  void end_definitions() { check(netcdf().enddef(id_), "enddef"); }
  void close() {
    open_ = false;
    check(netcdf().close(id_), "close");
  }
  int id() const { return id_; }

 private:
  int id_ = -1;
  bool open_ = false;
  std::string target_;
  fs::path directory_;  // where the file is being written (for the disk-full hint)
};

// One attribute of `var` (NC_GLOBAL for the dataset's), typed as given.
void put_attribute(Dataset& f, int var, const Attribute& a) {
  const char* name = a.name.c_str();
  if (const std::string* text = std::get_if<std::string>(&a.value)) {
    f.text(var, name, *text);
  } else if (const double* d = std::get_if<double>(&a.value)) {
    f.check(netcdf().put_att_double(f.id(), var, name, NC_DOUBLE, 1, d), name);
  } else if (const int* i = std::get_if<int>(&a.value)) {
    f.check(netcdf().put_att_int(f.id(), var, name, NC_INT, 1, i), name);
  } else {
    const auto& v = std::get<std::vector<double>>(a.value);
    f.check(netcdf().put_att_double(f.id(), var, name, NC_DOUBLE, v.size(), v.data()), name);
  }
}

// Defines and writes `ds` in the order its dimensions and variables were
// added (labelled_dataset.hpp), each data variable with a `coordinates`
// attribute naming its auxiliary coordinates after its own attributes, as
// xarray writes them.
void write_one(const fs::path& tmp, const fs::path& target, const LabelledDataset& ds) {
  Dataset f(tmp, target.string());
  std::vector<int> dim_ids;
  const auto& dims = ds.dimensions();
  const auto& vars = ds.variables();
  auto dim_id = [&](const std::string& name) {
    for (std::size_t k = 0; k < dim_ids.size(); ++k)
      if (dims[k].name == name) return dim_ids[k];
    throw Error(fmt::format("dataset: dimension '{}' used before it was added", name));
  };
  std::vector<int> var_ids;
  std::size_t next_dim = 0;
  for (std::size_t v = 0; v <= vars.size(); ++v) {
    for (; next_dim < dims.size() && dims[next_dim].variables_before <= v; ++next_dim)
      dim_ids.push_back(f.dim(dims[next_dim].name.c_str(), dims[next_dim].size));
    if (v == vars.size()) break;
    const DatasetVariable& var = vars[v];
    std::vector<int> ids;
    for (const std::string& d : var.dims) ids.push_back(dim_id(d));
    const bool strings = std::holds_alternative<std::vector<std::string>>(var.values);
    const int id = f.var(var.name.c_str(), strings ? NC_STRING : NC_DOUBLE, std::move(ids));
    for (const Attribute& a : var.attributes) put_attribute(f, id, a);
    if (!var.coordinate && !ds.is_dimension(var.name)) {
      const std::vector<std::string> coords = ds.coordinates_of(var);
      if (!coords.empty()) f.text(id, "coordinates", fmt::format("{}", fmt::join(coords, " ")));
    }
    var_ids.push_back(id);
  }
  for (const Attribute& a : ds.attributes()) put_attribute(f, NC_GLOBAL, a);
  // Auxiliary coordinates no data variable lists (their dimensions are in
  // none, e.g. Capytaine's rotation_center) go into the global `coordinates`
  // attribute, where xarray looks for them when it opens the file.
  std::vector<std::string> unattached;
  for (const DatasetVariable& c : vars) {
    if (!c.coordinate) continue;
    bool listed = false;
    for (const DatasetVariable& v : vars) {
      if (v.coordinate || ds.is_dimension(v.name)) continue;
      const auto coords = ds.coordinates_of(v);
      listed |= std::find(coords.begin(), coords.end(), c.name) != coords.end();
    }
    if (!listed) unattached.push_back(c.name);
  }
  if (!unattached.empty()) f.text(NC_GLOBAL, "coordinates", fmt::format("{}", fmt::join(unattached, " ")));
  f.end_definitions();
  for (std::size_t v = 0; v < vars.size(); ++v) {
    if (const auto* numbers = std::get_if<std::vector<double>>(&vars[v].values)) {
      f.put(var_ids[v], *numbers);
    } else {
      std::vector<const char*> labels;
      for (const std::string& l : std::get<std::vector<std::string>>(vars[v].values)) labels.push_back(l.c_str());
      f.put_strings(var_ids[v], labels);
    }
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
    write_one(files.stage_path(target), target, capytaine_dataset(db, s));
  }
  return files.commit();
}

}  // namespace seastrip::io
