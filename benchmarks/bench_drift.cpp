// The cost of the mean wave forces: a full close-fit run of the Wigley I
// (40 strips x 100 frequencies x 13 headings, at zero speed and at zero plus
// Fn 0.3) without and with mean_drift on the same StripTheory, whose cached
// sections the mean forces reuse. The target: under 30% added to a run.
#include <benchmark/benchmark.h>

#include <numbers>

#include "seastrip/drift/mean_drift.hpp"
#include "wigley_case.hpp"

namespace {

using namespace seastrip;

SeakeepingInput wigley(bool with_speed) {
  return benchmarks::wigley_input(with_speed ? std::vector<double>{0.0, 1.628} : std::vector<double>{0.0});
}

void BM_Run(benchmark::State& state, bool with_speed, bool with_drift) {
  const auto model = make_section_model("closefit");
  const SeakeepingInput in = wigley(with_speed);
  for (auto _ : state) {
    const StripTheory strips(in.strips, *model, in.environment, in.hydrostatics.centre_of_gravity,
                             in.hydrostatics.displacement_mass);
    const SeakeepingResult r = run_seakeeping(in, strips);
    if (with_drift) benchmark::DoNotOptimize(mean_drift(in, r, strips));
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK_CAPTURE(BM_Run, zero_speed, false, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, zero_speed_with_mean_forces, false, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, two_speeds, true, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, two_speeds_with_mean_forces, true, true)->Unit(benchmark::kMillisecond);

// The mean forces alone on a finished run (sections cached): their share of
// a run without the noise of timing two whole runs on a loaded machine.
void BM_MeanForcesOnly(benchmark::State& state, bool with_speed) {
  const auto model = make_section_model("closefit");
  const SeakeepingInput in = wigley(with_speed);
  const StripTheory strips(in.strips, *model, in.environment, in.hydrostatics.centre_of_gravity,
                           in.hydrostatics.displacement_mass);
  const SeakeepingResult r = run_seakeeping(in, strips);
  for (auto _ : state) benchmark::DoNotOptimize(mean_drift(in, r, strips));
}
BENCHMARK_CAPTURE(BM_MeanForcesOnly, zero_speed, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MeanForcesOnly, two_speeds, true)->Unit(benchmark::kMillisecond);

}  // namespace
