// Cost of the barge closed form: one regular wave (heave and roll with the
// validity checks), and the C_A table lookup it does once per barge.
#include <benchmark/benchmark.h>

#include <numbers>

#include "seastrip/barge/barge.hpp"

namespace {

seastrip::BargeParticulars north_sea_barge() {
  seastrip::BargeParticulars p;
  p.length = 91.44;
  p.breadth = 27.43;
  p.draft = 4.0;
  p.kg = 6.7;
  p.roll_gyration = 0.35 * 27.43;
  return p;
}

void BM_BargeRespond(benchmark::State& state) {
  const seastrip::Barge barge(north_sea_barge());
  seastrip::RegularWave w;
  w.omega = 0.6;
  w.heading = std::numbers::pi / 2.0;
  for (auto _ : state) {
    w.omega += 1e-9;
    benchmark::DoNotOptimize(barge.respond(w, seastrip::DampingSpec::ratio(0.1),
                                           seastrip::DampingSpec::ratio(0.05)));
  }
}
BENCHMARK(BM_BargeRespond);

void BM_BargeConstruct(benchmark::State& state) {
  seastrip::BargeParticulars p = north_sea_barge();
  for (auto _ : state) {
    p.breadth += 1e-9;
    benchmark::DoNotOptimize(seastrip::Barge(p));
  }
}
BENCHMARK(BM_BargeConstruct);

}  // namespace
