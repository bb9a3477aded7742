// A full strip-theory run (docs/performance.md#bench_seakeeping): 40 strips x 100 frequencies x
// 13 headings on the Wigley I hull, split into its parts: the section solves
// (once per strip and frequency, shared by all headings), the integration over
// the length, and the 6x6 solves.
#include <benchmark/benchmark.h>

#include <numbers>

#include "seastrip/motion/seakeeping.hpp"
#include "wigley_case.hpp"

namespace {

using namespace seastrip;

struct Case {
  SeakeepingInput input = benchmarks::wigley_input();
};

const Case& wigley() {
  static const Case c;
  return c;
}

void BM_FullRun(benchmark::State& state, const char* method) {
  const auto model = make_section_model(method);
  for (auto _ : state) benchmark::DoNotOptimize(run_seakeeping(wigley().input, *model));
}
BENCHMARK_CAPTURE(BM_FullRun, halfcircle, "halfcircle")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FullRun, lewis, "lewis")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FullRun, closefit, "closefit")->Unit(benchmark::kMillisecond);

// The two-speed case: two speeds (0 and Fn = 0.3). With speed every heading has
// its own encounter frequencies (~1200 distinct omega_e here); the sections
// are solved on a grid of encounter frequencies and interpolated
// (StripTheoryOptions::encounter_frequency_step; 2% where the coefficients
// change most, growing linearly with the frequency to 15 times that above
// there and to 20 times below).
void BM_FullRunTwoSpeeds(benchmark::State& state) {
  const auto model = make_section_model("closefit");
  SeakeepingInput in = wigley().input;
  in.speeds = {0.0, 1.628};
  for (auto _ : state) benchmark::DoNotOptimize(run_seakeeping(in, *model));
}
BENCHMARK(BM_FullRunTwoSpeeds)->Unit(benchmark::kMillisecond);

// The parts, close-fit: sections alone (a fresh StripTheory solves them), and
// integration plus solves with the sections cached.
void BM_SectionSolves(benchmark::State& state) {
  const auto model = make_section_model("closefit");
  const auto& in = wigley().input;
  for (auto _ : state) {
    const StripTheory st(in.strips, *model, in.environment, in.hydrostatics.centre_of_gravity,
                         in.hydrostatics.displacement_mass);
    for (double w : in.omega) benchmark::DoNotOptimize(st.radiation(w, 0.0));
  }
}
BENCHMARK(BM_SectionSolves)->Unit(benchmark::kMillisecond);

void BM_IntegrationAndSolve(benchmark::State& state) {
  const auto model = make_section_model("closefit");
  const auto& in = wigley().input;
  const StripTheory st(in.strips, *model, in.environment, in.hydrostatics.centre_of_gravity,
                       in.hydrostatics.displacement_mass);
  for (double w : in.omega) st.radiation(w, 0.0);  // solve and cache the sections
  const Matrix6d mass = rigid_body_mass_matrix(in.hydrostatics.mass, in.gyration);
  for (auto _ : state) {
    for (double w : in.omega) {
      const RadiationMatrices r = st.radiation(w, 0.0);
      for (double b : in.headings)
        benchmark::DoNotOptimize(
            solve_motions(w, mass, r, Matrix6d::Zero(), in.hydrostatics.stiffness, st.excitation(w, b, 0.0).total()));
    }
  }
}
BENCHMARK(BM_IntegrationAndSolve)->Unit(benchmark::kMillisecond);

}  // namespace
