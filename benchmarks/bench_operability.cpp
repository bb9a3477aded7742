// Irregular seas and operability on the shipped North Sea barge (docs/performance.md#bench_operability): one
// short-term response (13 headings, 3 points, 93 frequencies), the operability
// over the IACS Rec. 34 diagram (17 Hs x 18 Tz, 4 criteria) by linear scaling,
// and the same with Ikeda's viscous roll damping, where every sea state is
// re-solved with the damping linearised for it. The seakeeping run itself is
// made once, outside the timings (bench_seakeeping times that).
#include <benchmark/benchmark.h>

#include <string>

#include "seastrip/workflow/case_file.hpp"
#include "seastrip/workflow/prepared_case.hpp"
#include "seastrip/presentation/json.hpp"
#include "seastrip/io/scatter_file.hpp"
#include "seastrip/operability/operability.hpp"
#include "seastrip/section/section_model.hpp"

namespace {

using namespace seastrip;

const std::string barge_dir = std::string(SEASTRIP_SOURCE_DIR) + "/hulls/north-sea-barge/";

struct BargeRun {
  workflow::CaseFile case_file;
  SeakeepingInput input;
  SeakeepingResult result;
  ScatterDiagram scatter;
  explicit BargeRun(ViscousRollDamping viscous) {
    workflow::PreparedCase pc = workflow::prepare_case(workflow::read_case_file(barge_dir + "north-sea-barge.yaml"));
    case_file = pc.case_file;
    input = workflow::seakeeping_input(pc);
    if (viscous != ViscousRollDamping::none) {
      input.roll_damping.critical_fraction = 0.0;
      input.roll_damping.viscous = viscous;
    }
    result = run_seakeeping(input, *make_section_model(case_file.analysis.method));
    scatter = io::read_scatter_file(barge_dir + "scatter-north-atlantic.csv");
  }
};

const BargeRun& linear_barge() {
  static const BargeRun run(ViscousRollDamping::none);
  return run;
}
const BargeRun& ikeda_barge() {
  static const BargeRun run(ViscousRollDamping::ikeda);
  return run;
}

// Without viscous damping one pass over the RAOs; with Ikeda's, the RAOs are
// solved again until the damping matches the sea's RMS roll velocity.
void BM_ShortTermResponse(benchmark::State& state, bool viscous) {
  const BargeRun& b = viscous ? ikeda_barge() : linear_barge();
  SeaState sea;
  sea.spectrum = Jonswap(3.0, 8.0);
  for (auto _ : state) benchmark::DoNotOptimize(short_term_response_linearised(b.input, b.result, sea));
}
BENCHMARK_CAPTURE(BM_ShortTermResponse, linear, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ShortTermResponse, ikeda, true)->Unit(benchmark::kMillisecond);

void BM_OperabilityLinear(benchmark::State& state) {
  const BargeRun& b = linear_barge();
  const OperabilityOptions& o = b.case_file.operability->options;
  for (auto _ : state) benchmark::DoNotOptimize(evaluate_operability(b.input, b.result, b.scatter, o));
}
BENCHMARK(BM_OperabilityLinear)->Unit(benchmark::kMillisecond);

void BM_OperabilityIkeda(benchmark::State& state) {
  const BargeRun& b = ikeda_barge();
  const OperabilityOptions& o = b.case_file.operability->options;
  const SeaStateRun run_at = [&b](const SeaState& sea) { return stochastically_linearised_run(b.input, b.result, sea); };
  for (auto _ : state)
    benchmark::DoNotOptimize(evaluate_operability_nonlinear(b.input, run_at, b.scatter, o, HsSearch{0.0, false}));
}
BENCHMARK(BM_OperabilityIkeda)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
