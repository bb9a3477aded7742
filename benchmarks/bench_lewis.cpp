// Cost of the Ursell-Tasai solution of one Lewis section at 100 frequencies
// (the unit of work of a strip-theory run: sections x frequencies), and of the
// half-circle method, which solves Ursell's semicircle for its damping.
#include <benchmark/benchmark.h>

#include <cmath>

#include "seastrip/section/half_circle.hpp"
#include "seastrip/section/lewis.hpp"

namespace {

using namespace seastrip;

// A typical midship-like Lewis form: B = 20 m, T = 8 m, sigma = 0.9, omega 0.2..2 rad/s
// (K M_s up to ~4.5, the upper end of ship seakeeping).
void BM_LewisSection100Frequencies(benchmark::State& state) {
  const Environment env;
  const LewisSectionModel model;
  const LewisForm form = fit_lewis_form(20.0, 8.0, 0.9);
  double sink = 0.0;
  for (auto _ : state) {
    for (int i = 0; i < 100; ++i) {
      const double omega = 0.2 + 1.8 * i / 99.0;
      const auto s = model.solve(form, omega, env);
      sink += s->coefficients().a33 + std::abs(s->wave_force(2.5).total()[1]);
    }
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * 100);  // section-frequencies
}
BENCHMARK(BM_LewisSection100Frequencies)->Unit(benchmark::kMillisecond);

// Radiation coefficients only, without keeping the potentials.
void BM_UrsellTasaiRadiation100Frequencies(benchmark::State& state) {
  const Environment env;
  const LewisForm form = fit_lewis_form(20.0, 8.0, 0.9);
  double sink = 0.0;
  for (auto _ : state) {
    for (int i = 0; i < 100; ++i) sink += solve_ursell_tasai(form, 0.2 + 1.8 * i / 99.0, env).coefficients.b33;
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * 100);
}
BENCHMARK(BM_UrsellTasaiRadiation100Frequencies)->Unit(benchmark::kMillisecond);

void BM_HalfCircle100Frequencies(benchmark::State& state) {
  const Environment env;
  const HalfCircleSectionModel model;
  double sink = 0.0;
  for (auto _ : state) {
    for (int i = 0; i < 100; ++i) sink += model.solve(20.0, 8.0, 0.2 + 1.8 * i / 99.0, env)->coefficients().b33;
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * 100);
}
BENCHMARK(BM_HalfCircle100Frequencies)->Unit(benchmark::kMillisecond);

}  // namespace
