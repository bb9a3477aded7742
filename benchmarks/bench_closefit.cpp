// Frank close-fit: one section at 100 frequencies, the unit of work of a strip
// theory run (cost per section-frequency = time per iteration / 100).
// The target and the measured history (per panel count, before and after each
// change) are in docs/performance.md#bench_closefit.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "seastrip/section/close_fit.hpp"

namespace {

using namespace seastrip;

Section semicircle() { return section_from_port_half(semicircle_port_half(1.0, 200)); }

std::vector<double> frequencies() {
  std::vector<double> omega;
  const Environment env;
  for (int k = 0; k < 100; ++k) omega.push_back(std::sqrt((0.05 + 2.95 * k / 99.0) * env.g));
  return omega;
}

// Panelling once per section (as the strip engine does), then radiation
// coefficients and the beam-sea wave force at every frequency.
void semicircle_at_100_frequencies(benchmark::State& state, const CloseFit& cf) {
  const Section s = semicircle();
  const Environment env;
  const auto omega = frequencies();
  for (auto _ : state) {
    const auto panels = cf.prepare(s);
    for (double w : omega) {
      const auto sol = cf.solve(panels, w, env);
      benchmark::DoNotOptimize(sol->coefficients().b33);
      benchmark::DoNotOptimize(sol->wave_force(0.5 * std::numbers::pi));
    }
  }
  // items_per_second = section-frequencies per second; its inverse is the cost.
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(omega.size()));
}

void BM_CloseFitSection100Frequencies(benchmark::State& state) {
  CloseFitOptions options;
  options.panels = static_cast<int>(state.range(0));
  options.panels_per_wavelength = 0.0;  // N fixed: the cost of one discretisation
  semicircle_at_100_frequencies(state, CloseFit(options));
}
BENCHMARK(BM_CloseFitSection100Frequencies)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

// The same without the irregular-frequency lid (CloseFitOptions::
// suppress_irregular_frequencies = false): the lid's share of a solve, its
// max(3, N/8) panels on the half waterplane adding about a fifth to the E1
// arguments and to the unknowns. Not an option a run should take (the lid-free
// solve is off near the first irregular frequency, and its a33 below it,
// docs/performance.md "The lid below the first irregular frequency").
void BM_CloseFitSection100FrequenciesWithoutLid(benchmark::State& state) {
  CloseFitOptions options;
  options.panels = static_cast<int>(state.range(0));
  options.panels_per_wavelength = 0.0;
  options.suppress_irregular_frequencies = false;
  semicircle_at_100_frequencies(state, CloseFit(options));
}
BENCHMARK(BM_CloseFitSection100FrequenciesWithoutLid)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

// The defaults (CloseFitOptions{}: 32 panels raised with the frequency to 120
// per wavelength, capped at 64): what a run pays for the accuracy over KR 0.05-3
// (the levels are panelled at the first frequency that needs them, in the loop).
void BM_CloseFitSection100FrequenciesAtTheDefaults(benchmark::State& state) {
  semicircle_at_100_frequencies(state, CloseFit{});
}
BENCHMARK(BM_CloseFitSection100FrequenciesAtTheDefaults)->Unit(benchmark::kMillisecond);

// Finite depth: the same semicircle at h/T = 1.5 and 3 (second argument 10 h/T; 0
// for deep water, the reference measured in the same run). The per-depth work
// (bottom-image Rankine part, the remainder's node factors) is done at the first
// frequency of each iteration, as a strip's first frequency does it; per
// frequency the remainder adds two matrix products (node factors x panel
// factors) and the pole nodes (finite_depth_green.hpp).
void BM_CloseFitDepth100Frequencies(benchmark::State& state) {
  CloseFitOptions options;
  options.panels = static_cast<int>(state.range(0));
  options.panels_per_wavelength = 0.0;  // N fixed: the cost of one discretisation
  const CloseFit cf(options);
  const Section s = semicircle();
  Environment env;
  if (state.range(1) > 0) env.depth = 0.1 * static_cast<double>(state.range(1));  // T = 1
  const auto omega = frequencies();
  for (auto _ : state) {
    const auto panels = cf.prepare(s);
    for (double w : omega) {
      const auto sol = cf.solve(panels, w, env);
      benchmark::DoNotOptimize(sol->coefficients().b33);
      benchmark::DoNotOptimize(sol->wave_force(0.5 * std::numbers::pi));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(omega.size()));
}
BENCHMARK(BM_CloseFitDepth100Frequencies)
    ->Args({32, 0})
    ->Args({32, 15})
    ->Args({32, 30})
    ->Args({16, 0})
    ->Args({16, 15})
    ->Unit(benchmark::kMillisecond);

// The same through the generic SectionModel interface, which panels the section
// again at every call.
void BM_CloseFitInterface100Frequencies(benchmark::State& state) {
  CloseFitOptions options;
  options.panels = static_cast<int>(state.range(0));
  options.panels_per_wavelength = 0.0;  // N fixed: the cost of one discretisation
  const CloseFit cf(options);
  const SectionModel& model = cf;
  const Section s = semicircle();
  const Environment env;
  const auto omega = frequencies();
  for (auto _ : state) {
    for (double w : omega) benchmark::DoNotOptimize(model.solve(s, w, env)->coefficients().a33);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(omega.size()));
}
BENCHMARK(BM_CloseFitInterface100Frequencies)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

// Twin semicircles (demihulls R = 1 at y = +-3, N panels on each demihull's half,
// so 2N per demihull on the port side and its image) and the same section solved
// in full (no symmetry: one system of twice the size for the three modes).
Section twin_semicircles() {
  std::vector<WettedContour> hulls(2);
  for (int side = 0; side < 2; ++side) {
    const double c = side == 0 ? -3.0 : 3.0;
    for (int k = 0; k <= 200; ++k) {
      const double t = std::numbers::pi * k / 200;
      hulls[static_cast<std::size_t>(side)].points.emplace_back(c - std::cos(t), -std::sin(t));
    }
    hulls[static_cast<std::size_t>(side)].points.front().z() = 0.0;
    hulls[static_cast<std::size_t>(side)].points.back().z() = 0.0;
  }
  return make_section(hulls);
}

void twin_case(benchmark::State& state, const Section& s, bool use_symmetry) {
  CloseFitOptions options;
  options.panels = static_cast<int>(state.range(0));
  options.panels_per_wavelength = 0.0;  // N fixed: the cost of one discretisation
  options.use_symmetry = use_symmetry;
  const CloseFit cf(options);
  const Environment env;
  const auto omega = frequencies();
  for (auto _ : state) {
    const auto panels = cf.prepare(s);
    for (double w : omega) {
      const auto sol = cf.solve(panels, w, env);
      benchmark::DoNotOptimize(sol->coefficients().b33);
      benchmark::DoNotOptimize(sol->wave_force(0.5 * std::numbers::pi));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(omega.size()));
}

void BM_CloseFitTwin100Frequencies(benchmark::State& state) { twin_case(state, twin_semicircles(), true); }
BENCHMARK(BM_CloseFitTwin100Frequencies)->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond);

// The symmetric semicircle solved in full: what an asymmetric section of the same
// panel count costs.
void BM_CloseFitFullContour100Frequencies(benchmark::State& state) { twin_case(state, semicircle(), false); }
BENCHMARK(BM_CloseFitFullContour100Frequencies)->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond);

// The panelling alone (CloseFitSection: panel ends, normals, the Rankine part of
// the influence matrices and the logarithms of the wave term's geometry), at the
// panel counts of the frequency-adapted levels 32 * 2^(j/4) up to the cap of 64:
// made once per strip and level, it is what a run pays besides the solves. On a
// semicircle of ship scale (R = 8 m, the S-175's half-breadth and draft are 12.7
// and 9.5 m): the cost of glibc's complex logarithm depends on |w| (it takes a
// slower exact path for 0.5 <= |w| < 1 m, a large share of the pairs at R = 1 m).
void BM_CloseFitPanelling(benchmark::State& state) {
  CloseFitOptions options;
  options.panels = static_cast<int>(state.range(0));
  options.panels_per_wavelength = 0.0;
  const CloseFit cf(options);
  const Section s = section_from_port_half(semicircle_port_half(8.0, 200));
  for (auto _ : state) benchmark::DoNotOptimize(cf.prepare(s));
}
BENCHMARK(BM_CloseFitPanelling)->Arg(32)->Arg(46)->Arg(64)->Unit(benchmark::kMicrosecond);

}  // namespace
