"""sweep(): a dimension per key; on a Dask LocalCluster each member equals its own solve."""

import numpy as np
import pytest

import seastrip

KEYS = {"loading.draft": [3.5, 4.0], "loading.kg": [6.0, 6.7, 7.4]}


@pytest.fixture(scope="module")
def barge(hulls):
    return seastrip.load_case(hulls / "north-sea-barge" / "north-sea-barge.yaml", {
        "analysis.omega": {"from": 0.2, "to": 2.0, "count": 10}, "analysis.headings_deg": [180, 90],
        "analysis.strips": 20})


def _check_members(ds, case):
    assert ds["seastrip_rao"].dims[:2] == ("loading.draft", "loading.kg")
    for draft in KEYS["loading.draft"]:
        for kg in KEYS["loading.kg"]:
            single = seastrip.solve(case.with_overrides({"loading.draft": draft, "loading.kg": kg}), sectional=False)
            member = ds.sel({"loading.draft": draft, "loading.kg": kg})
            for name in ("seastrip_rao", "added_mass", "hydrostatic_stiffness", "seastrip_natural_period"):
                assert np.array_equal(member[name].values, single[name].transpose(*member[name].dims).values), name


def test_sweep_in_process(barge):
    ds = seastrip.sweep(barge, KEYS)
    _check_members(ds, barge)
    # A higher KG lowers GM and lengthens the roll period.
    roll = ds["seastrip_natural_period"].sel(seastrip_natural_mode="Roll", **{"loading.draft": 4.0})
    assert (np.diff(roll.values) > 0).all()


def test_sweep_on_a_local_cluster(barge):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            ds = seastrip.sweep(barge, KEYS, client=client)
    _check_members(ds, barge)


def test_sweep_checks_every_member_first(barge):
    with pytest.raises(seastrip.InputError, match="loading.draft"):
        seastrip.sweep(barge, {"loading.draft": [4.0, -1.0]})
