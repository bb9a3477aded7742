"""seastrip: strip-theory hydrodynamics and ship motions, from Python.

Every function here calls the C++ library's workflow layer (the same code the
``seastrip`` command line runs) and converts its results: labelled datasets
into ``xarray.Dataset`` objects laid out as Capytaine's, JSON documents into
dicts. Nothing of the physics is re-implemented in Python.

>>> import seastrip
>>> case = seastrip.load_case("hulls/barge/barge.yaml", {"loading.draft": 4.2})
>>> ds = seastrip.solve(case)
>>> ds["seastrip_rao"].sel(radiating_dof="Heave")
"""

from ._case import Case, case_from_dict, load_case
from ._jobs import (
    Error,
    InputError,
    SeastripWarning,
    barge,
    compare_barge,
    export,
    hydrostatics,
    operability,
    rao,
    report,
    response,
    sections,
    solve,
)
from ._dataset import merge_complex_values, separate_complex_values, to_netcdf
from ._sweep import sweep

__all__ = [
    "Case",
    "Error",
    "InputError",
    "SeastripWarning",
    "barge",
    "case_from_dict",
    "compare_barge",
    "export",
    "hydrostatics",
    "load_case",
    "merge_complex_values",
    "operability",
    "rao",
    "report",
    "response",
    "sections",
    "separate_complex_values",
    "solve",
    "sweep",
    "to_netcdf",
]
