"""The labelled datasets of the C++ library as xarray objects.

The library hands over each speed's dataset exactly as its netCDF writer
writes it (complex values split along a ``complex`` dimension, Capytaine's
file layout); here it becomes an ``xarray.Dataset`` with complex values merged
(Capytaine's in-memory layout) and the speeds concatenated along
``forward_speed``."""

from __future__ import annotations

import numpy as np
import xarray as xr


def from_raw(raw) -> xr.Dataset:
    """One speed's dataset, complex values still split (the file's layout)."""
    coords, data_vars = {}, {}
    for name, dims, values, attrs, is_coordinate in raw["variables"]:
        if isinstance(values, list):  # labels or flags, flat in row-major order
            sizes = dict(raw["dims"])
            values = np.array(values, dtype=str).reshape([sizes[d] for d in dims])
        variable = xr.Variable(dims, values, attrs=dict(attrs))
        (coords if is_coordinate else data_vars)[name] = variable
    return xr.Dataset(data_vars=data_vars, coords=coords, attrs=dict(raw["attrs"]))


def merge_complex_values(ds: xr.Dataset) -> xr.Dataset:
    """Variables with a ``complex`` (re, im) dimension as complex numbers, that dimension dropped."""
    if "complex" not in ds.dims:
        return ds
    ds = ds.copy()
    for name in list(ds.data_vars) + [c for c in ds.coords if c != "complex"]:
        da = ds[name]
        if "complex" in da.dims:
            merged = da.sel(complex="re", drop=True) + 1j * da.sel(complex="im", drop=True)
            merged.attrs = da.attrs
            ds[name] = merged
    return ds.drop_vars("complex")


def separate_complex_values(ds: xr.Dataset) -> xr.Dataset:
    """The inverse: complex variables as (complex=[re, im], ...) real arrays, as netCDF stores them."""
    ds = ds.copy()
    for name in list(ds.data_vars):
        da = ds[name]
        if np.iscomplexobj(da.values):
            split = xr.concat([da.real, da.imag], dim="complex").transpose("complex", *da.dims)
            split.attrs = da.attrs
            ds[name] = split
    if "complex" in ds.dims:
        ds = ds.assign_coords(complex=["re", "im"])
    return ds


def to_netcdf(ds: xr.Dataset, path) -> None:
    """Writes a dataset of this package (a solve or a sweep) as netCDF-4, complex values split."""
    out = separate_complex_values(ds)
    for name, value in list(out.attrs.items()):
        if isinstance(value, (list, tuple)):
            out.attrs[name] = "\n".join(str(v) for v in value)
    out.to_netcdf(path)


def combine_speeds(datasets) -> xr.Dataset:
    """One dataset per speed into one, along ``forward_speed`` when there are several.

    Variables that do not change with speed (inertia, stiffness, the
    zero-speed sectional data) stay as they are; the others get the
    ``forward_speed`` dimension."""
    if len(datasets) == 1:
        return datasets[0]
    return xr.concat(datasets, dim="forward_speed", data_vars="different", coords="different",
                     compat="equals", combine_attrs="drop_conflicts")
