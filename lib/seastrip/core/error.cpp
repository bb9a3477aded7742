#include "seastrip/core/error.hpp"

namespace seastrip {
namespace {
std::string compose(const std::string& source, const std::string& location,
                    const std::string& message) {
  std::string out = source;
  if (!location.empty()) out += (out.empty() ? "" : ":") + location;
  if (!out.empty()) out += ": ";
  return out + message;
}
}  // namespace

InputError::InputError(std::string source, std::string location, std::string message)
    : Error(compose(source, location, message)),
      source_(std::move(source)),
      location_(std::move(location)),
      message_(std::move(message)) {}

OptionError::OptionError(std::string options, std::string field, std::string constraint)
    : Error(options + "::" + field + ": " + constraint),
      options_(std::move(options)),
      field_(std::move(field)),
      constraint_(std::move(constraint)) {}

}  // namespace seastrip
