"""Parameter sweeps: one case, several values of some of its keys, every
combination solved, one dataset with a dimension per swept key.

Distribution is Dask's (``dask.distributed``), not seastrip's own: given a
``Client``, each member is a task on its workers, which are processes, so the
GIL plays no part. What travels is plain data: the member's case (YAML text,
source path, overrides) out, and its datasets' numpy arrays back; no C++
object is pickled. The hull file a case names must be readable at the same
path on every worker (a shared file system on a real cluster)."""

from __future__ import annotations

import itertools
import warnings as _warnings
from typing import Any, Dict, Mapping, Optional, Sequence

import xarray as xr

from ._case import Case
from ._dataset import combine_speeds, from_raw, merge_complex_values
from ._jobs import SeastripWarning


def _solve_member(text: str, source: str, overrides, sectional: bool):
    # Runs where the task runs (a worker process, or here); returns plain data.
    from . import _seastrip

    return _seastrip.solve(text, source, list(overrides), sectional)


def sweep(case: Case, parameters: Mapping[str, Sequence[Any]], client: Optional[Any] = None,
          sectional: bool = False) -> xr.Dataset:
    """Solves ``case`` for every combination of ``parameters`` (dotted keys to lists of values).

    Returns the members' datasets (as ``solve`` gives them) combined, with one
    dimension per key, named as the key (e.g. ``loading.draft``), in the
    order given. ``client``: a ``dask.distributed.Client``; without one the
    members run here, one after the other. Each member's case is checked
    before any is run, so a bad value fails at once, naming its key.
    ``sectional`` as for ``solve`` (off by default: sweeps are for the
    ship's coefficients and motions)."""
    if not isinstance(case, Case):
        raise TypeError(f"expected a seastrip.Case, got {type(case).__name__}")
    if not parameters:
        raise ValueError("sweep needs at least one key with a list of values")
    keys = list(parameters)
    values = [list(parameters[k]) for k in keys]
    for k, v in zip(keys, values):
        if not v:
            raise ValueError(f"sweep: '{k}' has no values")
    members = []
    for combination in itertools.product(*values):
        member = case.with_overrides(dict(zip(keys, combination)))  # checked here
        members.append(member)

    args = [(m.text, m.source, tuple(m.overrides), sectional) for m in members]
    if client is None:
        results = [_solve_member(*a) for a in args]
    else:
        futures = [client.submit(_solve_member, *a, pure=False) for a in args]
        results = client.gather(futures)

    datasets, all_warnings = [], []
    for (raw, warnings), combination in zip(results, itertools.product(*values)):
        ds = combine_speeds([merge_complex_values(from_raw(r)) for r in raw])
        ds.attrs.pop("seastrip_warnings", None)
        label = ", ".join(f"{k}={v}" for k, v in zip(keys, combination))
        all_warnings += [f"{label}: {w}" for w in warnings]
        datasets.append(ds.expand_dims({k: [v] for k, v in zip(keys, combination)}))
    for w in all_warnings:
        _warnings.warn(w, SeastripWarning, stacklevel=2)

    # Nest the flat list in the order itertools.product made it, then combine.
    def nest(flat, shape):
        if len(shape) == 1:
            return list(flat)
        step = len(flat) // shape[0]
        return [nest(flat[i * step:(i + 1) * step], shape[1:]) for i in range(shape[0])]

    nested = nest(datasets, [len(v) for v in values])
    combined = xr.combine_nested(nested, concat_dim=keys, data_vars="all", coords="different",
                                 compat="equals", combine_attrs="drop_conflicts")
    combined.attrs["seastrip_sweep"] = list(keys)
    combined.attrs["seastrip_warnings"] = all_warnings
    return combined
