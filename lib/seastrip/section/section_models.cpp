#include <fmt/format.h>

#include "seastrip/core/error.hpp"
#include "seastrip/section/close_fit.hpp"
#include "seastrip/section/half_circle.hpp"
#include "seastrip/section/lewis.hpp"
#include "seastrip/section/section_model.hpp"
#include "seastrip/section/section_options.hpp"

namespace seastrip {
namespace {

class SectionCopy final : public PreparedSection {
 public:
  SectionCopy(const SectionModel& model, Section section) : model_(model), section_(std::move(section)) {}
  std::unique_ptr<SectionSolution> solve(double omega, const Environment& env) const override {
    return model_.solve(section_, omega, env);
  }

 private:
  const SectionModel& model_;
  Section section_;
};

}  // namespace

SectionWaveForce SectionSolution::weighted_wave_force_at_speed(std::span<const WeightedSolution> stencil,
                                                               double heading_rad, double wave_frequency) const {
  SectionWaveForce sum;
  for (const WeightedSolution& n : stencil) {
    const SectionWaveForce f = n.solution->wave_force_at_speed(heading_rad, wave_frequency);
    for (std::size_t j = 0; j < 3; ++j) {
      sum.froude_krylov[j] += n.froude_krylov_weight * f.froude_krylov[j];
      sum.diffraction[j] += n.diffraction_weight * f.diffraction[j];
    }
  }
  return sum;
}

std::unique_ptr<PreparedSection> SectionModel::prepare_section(const Section& section) const {
  return std::make_unique<SectionCopy>(*this, section);
}

SectionMethod section_method_named(std::string_view name) {
  if (const auto method = value_named(kSectionMethodNames, name)) return *method;
  throw Error(fmt::format("unknown section method '{}': expected {}", name,
                          fmt::join(names_of(kSectionMethodNames), ", ")));
}

std::unique_ptr<SectionModel> make_section_model(SectionMethod method) {
  return make_section_model(method, SectionModelOptions{});
}

std::unique_ptr<SectionModel> make_section_model(std::string_view method) {
  return make_section_model(section_method_named(method), SectionModelOptions{});
}

std::unique_ptr<SectionModel> make_section_model(std::string_view method, const SectionModelOptions& options) {
  return make_section_model(section_method_named(method), options);
}

std::unique_ptr<SectionModel> make_section_model(SectionMethod method, const SectionModelOptions& options) {
  switch (method) {
    case SectionMethod::half_circle: return std::make_unique<HalfCircleSectionModel>(options.half_circle);
    case SectionMethod::lewis: return std::make_unique<LewisSectionModel>(options.lewis);
    case SectionMethod::close_fit: return std::make_unique<CloseFit>(options.close_fit);
  }
  throw Error("unknown section method");
}

}  // namespace seastrip
