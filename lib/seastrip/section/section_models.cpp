#include <fmt/format.h>

#include "seastrip/core/error.hpp"
#include "seastrip/section/close_fit.hpp"
#include "seastrip/section/half_circle.hpp"
#include "seastrip/section/lewis.hpp"
#include "seastrip/section/section_model.hpp"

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
  if (method == "halfcircle") return std::make_unique<HalfCircleSectionModel>();
  if (method == "lewis") return std::make_unique<LewisSectionModel>();
  if (method == "closefit") return std::make_unique<CloseFit>();
  throw Error(fmt::format("unknown section method '{}': expected halfcircle, lewis or closefit", method));
}

}  // namespace seastrip
