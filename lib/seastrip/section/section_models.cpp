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

std::unique_ptr<PreparedSection> SectionModel::prepare_section(const Section& section) const {
  return std::make_unique<SectionCopy>(*this, section);
}

std::unique_ptr<SectionModel> make_section_model(std::string_view method) {
  return make_section_model(method, SectionModelOptions{});
}

std::unique_ptr<SectionModel> make_section_model(std::string_view method, const SectionModelOptions& options) {
  if (method == "halfcircle") return std::make_unique<HalfCircleSectionModel>(options.half_circle);
  if (method == "lewis") return std::make_unique<LewisSectionModel>(options.lewis);
  if (method == "closefit") return std::make_unique<CloseFit>(options.close_fit);
  throw Error(fmt::format("unknown section method '{}': expected halfcircle, lewis or closefit", method));
}

}  // namespace seastrip
