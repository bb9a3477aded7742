"""seastrip from Python, notebook style: the North Sea barge solved, its RAOs
plotted, a draft x KG sweep on a Dask cluster and the results in netCDF.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/barge_sweep.py [OUTDIR]

matplotlib is optional (Debian python3-matplotlib): without it the plots are
skipped. With SEASTRIP_EXAMPLE_QUICK=1 the grids are coarse (the test suite
runs it that way). The body is a function run under `if __name__ ==
"__main__"` because Dask starts its worker processes by spawning, which
imports this file again in each of them."""

# %% Setup
import os
import pathlib
import sys

import numpy as np

import seastrip


def main():
    here = pathlib.Path(__file__).resolve().parent
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    out.mkdir(parents=True, exist_ok=True)
    quick = os.environ.get("SEASTRIP_EXAMPLE_QUICK") == "1"
    coarse = {"analysis.omega": {"from": 0.2, "to": 2.0, "count": 12}, "analysis.headings_deg": [180, 90],
              "analysis.strips": 20} if quick else {}

    # %% Load the case (dotted overrides are checked like the file) and solve
    case = seastrip.load_case(here.parent / "hulls" / "north-sea-barge" / "north-sea-barge.yaml", coarse)
    ds = seastrip.solve(case)
    print(ds)
    heave = abs(ds["seastrip_rao"].sel(radiating_dof="Heave"))
    roll = abs(ds["seastrip_rao"].sel(radiating_dof="Roll")) * 180 / np.pi
    print("roll natural period [s]:", float(ds["seastrip_natural_period"].sel(seastrip_natural_mode="Roll")))

    # %% Plot the RAOs (optional)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        plt = None
    if plt is not None:
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.5))
        for beta in ds.wave_direction.values:
            label = f"{np.degrees(beta):.0f} deg"
            axes[0].plot(ds.omega, heave.sel(wave_direction=beta), label=label)
            axes[1].plot(ds.omega, roll.sel(wave_direction=beta), label=label)
        axes[0].set(xlabel="omega [rad/s]", ylabel="heave [m/m]")
        axes[1].set(xlabel="omega [rad/s]", ylabel="roll [deg/m]")
        axes[0].legend()
        fig.tight_layout()
        fig.savefig(out / "barge_rao.png", dpi=100)

    # %% Sweep draft x KG on a Dask cluster (a LocalCluster here; the same call
    # takes a Client of an SSH or job-queue cluster)
    from distributed import Client, LocalCluster

    drafts = [3.5, 4.0, 4.5]
    kgs = [6.0, 6.7, 7.4, 8.1]
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        sweep = seastrip.sweep(case, {"loading.draft": drafts, "loading.kg": kgs}, client=client)
    roll_period = sweep["seastrip_natural_period"].sel(seastrip_natural_mode="Roll")
    print("roll natural period [s], draft x KG:")
    print(roll_period.to_pandas() if hasattr(roll_period, "to_pandas") else roll_period.values)
    if plt is not None:
        fig, ax = plt.subplots(figsize=(5, 3.5))
        for draft in drafts:
            ax.plot(kgs, roll_period.sel({"loading.draft": draft}), marker="o", label=f"T = {draft} m")
        ax.set(xlabel="KG [m]", ylabel="roll natural period [s]")
        ax.legend()
        fig.tight_layout()
        fig.savefig(out / "barge_roll_period.png", dpi=100)

    # %% Write netCDF: the single case as the CLI writes it, the sweep through xarray
    seastrip.export(case, out / "barge.nc", format="netcdf")
    seastrip.to_netcdf(sweep, out / "barge_sweep.nc")
    print("wrote", out / "barge.nc", "and", out / "barge_sweep.nc")


if __name__ == "__main__":
    main()
