#pragma once
// A hydrodynamic database as netCDF-4 files, one per speed, each the
// Capytaine-layout dataset of that speed (capytaine_dataset.hpp gives the
// layout; the Python package returns the same datasets), so Python opens them
// with xarray and Capytaine's own tools.
//
// One speed per file, as Capytaine's forward_speed is a scalar of a dataset:
// with one speed the file is PATH itself; with several, PATH_U<speed>.nc
// (before the extension) for each, e.g. ship_U0.nc, ship_U5.nc.

#include <filesystem>
#include <vector>

#include "seastrip/io/database.hpp"

namespace seastrip::io {

// The file the speed with index `speed` goes to (see above).
std::filesystem::path netcdf_path(const std::filesystem::path& path, const HydroDatabase& db, std::size_t speed);

// Writes every speed's file: each to a temporary name in the target's
// directory first, renamed into place only when all are complete, so a
// failure leaves no file. Returns the paths. Throws InputError naming the path.
std::vector<std::filesystem::path> write_netcdf(const std::filesystem::path& path, const HydroDatabase& db);

}  // namespace seastrip::io
