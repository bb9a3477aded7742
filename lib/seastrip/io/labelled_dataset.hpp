#pragma once
// A labelled dataset in the netCDF / xarray data model: named dimensions,
// variables over them (row-major values, numbers or strings) with attributes,
// and global attributes. It is the one description of a run's results that
// every array exporter reads: the netCDF writer writes it as it is, and the
// Python package turns the same object into an xarray.Dataset, so the file
// and the in-memory dataset cannot drift apart (docs/design.md, "io").
//
// Coordinates follow xarray's rules: a variable named as a dimension is that
// dimension's coordinate; a variable marked `coordinate` is an auxiliary
// (non-dimension) coordinate, which the netCDF writer lists in the
// `coordinates` attribute of every data variable whose dimensions contain its
// own, as xarray does when it writes a file (and reads back).

#include <cstddef>
#include <string>
#include <variant>
#include <vector>

namespace seastrip::io {

using AttributeValue = std::variant<std::string, double, int, std::vector<double>>;

struct Attribute {
  std::string name;
  AttributeValue value;
};

struct Dimension {
  std::string name;
  std::size_t size = 0;
  // How many variables were added before it: a writer that defines things in
  // the order they were added (so its file is the same from run to run and
  // release to release) defines this dimension before variable number
  // `variables_before`.
  std::size_t variables_before = 0;
};

struct DatasetVariable {
  std::string name;
  std::vector<std::string> dims;  // outermost first
  // Row-major over `dims` (the last dimension varies fastest); a scalar has
  // no dims and one value.
  std::variant<std::vector<double>, std::vector<std::string>> values;
  std::vector<Attribute> attributes;  // in the order they are written
  bool coordinate = false;            // an auxiliary coordinate (see above)

  DatasetVariable& attribute(std::string attribute_name, AttributeValue value);
};

class LabelledDataset {
 public:
  // Adds a dimension. Throws Error when the name is taken.
  void add_dimension(std::string name, std::size_t size);
  // Adds a variable of numbers or strings over existing dimensions. Throws
  // Error when a dimension is unknown, the number of values does not match
  // the shape, or the name is taken.
  DatasetVariable& add(std::string name, std::vector<std::string> dims, std::vector<double> values);
  DatasetVariable& add(std::string name, std::vector<std::string> dims, std::vector<std::string> values);
  // An auxiliary coordinate (DatasetVariable::coordinate).
  DatasetVariable& add_coordinate(std::string name, std::vector<std::string> dims, std::vector<double> values);
  void attribute(std::string name, AttributeValue value);

  const std::vector<Dimension>& dimensions() const { return dimensions_; }
  const std::vector<DatasetVariable>& variables() const { return variables_; }
  const std::vector<Attribute>& attributes() const { return attributes_; }

  std::size_t size(const std::string& dimension) const;  // throws Error when absent
  const DatasetVariable* find(const std::string& name) const;
  bool is_dimension(const std::string& name) const;
  // The names of the auxiliary coordinates whose dimensions are all among
  // `variable`'s (what xarray lists in its `coordinates` attribute), in the
  // order they were added.
  std::vector<std::string> coordinates_of(const DatasetVariable& variable) const;

 private:
  DatasetVariable& add_variable(DatasetVariable v, std::size_t count);
  std::vector<Dimension> dimensions_;
  std::vector<DatasetVariable> variables_;
  std::vector<Attribute> attributes_;
};

}  // namespace seastrip::io
