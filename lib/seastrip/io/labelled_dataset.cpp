// The labelled dataset; definitions in labelled_dataset.hpp.
#include "seastrip/io/labelled_dataset.hpp"

#include <fmt/format.h>
#include <algorithm>

#include "seastrip/core/error.hpp"

namespace seastrip::io {

DatasetVariable& DatasetVariable::attribute(std::string attribute_name, AttributeValue value) {
  attributes.push_back({std::move(attribute_name), std::move(value)});
  return *this;
}

void LabelledDataset::add_dimension(std::string name, std::size_t size) {
  if (is_dimension(name)) throw Error(fmt::format("dataset: dimension '{}' added twice", name));
  dimensions_.push_back({std::move(name), size, variables_.size()});
}

DatasetVariable& LabelledDataset::add_variable(DatasetVariable v, std::size_t count) {
  if (find(v.name) != nullptr) throw Error(fmt::format("dataset: variable '{}' added twice", v.name));
  std::size_t expected = 1;
  for (const std::string& d : v.dims) expected *= size(d);
  if (count != expected)
    throw Error(fmt::format("dataset: variable '{}' has {} values, its dimensions hold {}", v.name, count, expected));
  variables_.push_back(std::move(v));
  return variables_.back();
}

DatasetVariable& LabelledDataset::add(std::string name, std::vector<std::string> dims, std::vector<double> values) {
  const std::size_t n = values.size();
  return add_variable({std::move(name), std::move(dims), std::move(values), {}, false}, n);
}

DatasetVariable& LabelledDataset::add(std::string name, std::vector<std::string> dims,
                                      std::vector<std::string> values) {
  const std::size_t n = values.size();
  return add_variable({std::move(name), std::move(dims), std::move(values), {}, false}, n);
}

DatasetVariable& LabelledDataset::add_coordinate(std::string name, std::vector<std::string> dims,
                                                 std::vector<double> values) {
  DatasetVariable& v = add(std::move(name), std::move(dims), std::move(values));
  v.coordinate = true;
  return v;
}

void LabelledDataset::attribute(std::string name, AttributeValue value) {
  attributes_.push_back({std::move(name), std::move(value)});
}

std::size_t LabelledDataset::size(const std::string& dimension) const {
  for (const Dimension& d : dimensions_)
    if (d.name == dimension) return d.size;
  throw Error(fmt::format("dataset: no dimension '{}'", dimension));
}

const DatasetVariable* LabelledDataset::find(const std::string& name) const {
  for (const DatasetVariable& v : variables_)
    if (v.name == name) return &v;
  return nullptr;
}

bool LabelledDataset::is_dimension(const std::string& name) const {
  return std::any_of(dimensions_.begin(), dimensions_.end(), [&](const Dimension& d) { return d.name == name; });
}

std::vector<std::string> LabelledDataset::coordinates_of(const DatasetVariable& variable) const {
  std::vector<std::string> out;
  for (const DatasetVariable& c : variables_) {
    if (!c.coordinate || c.name == variable.name) continue;
    const bool within = std::all_of(c.dims.begin(), c.dims.end(), [&](const std::string& d) {
      return std::find(variable.dims.begin(), variable.dims.end(), d) != variable.dims.end();
    });
    if (within) out.push_back(c.name);
  }
  return out;
}

}  // namespace seastrip::io
