// The labelled dataset every array exporter reads (io/labelled_dataset.hpp):
// shapes checked, coordinates found by xarray's rule, definition order kept.
#include <gtest/gtest.h>

#include "seastrip/core/error.hpp"
#include "seastrip/io/labelled_dataset.hpp"

namespace seastrip::io {
namespace {

LabelledDataset small() {
  LabelledDataset ds;
  ds.add_dimension("omega", 2);
  ds.add_dimension("dof", 3);
  ds.add("omega", {"omega"}, std::vector<double>{0.5, 1.0});
  ds.add("dof", {"dof"}, std::vector<std::string>{"Surge", "Sway", "Heave"});
  ds.add_coordinate("g", {}, {9.81});
  ds.add_coordinate("period", {"omega"}, {12.566, 6.283});
  ds.add_coordinate("by_dof", {"dof"}, {1, 2, 3});
  ds.add("force", {"omega", "dof"}, std::vector<double>(6, 1.0));
  ds.add("mass", {}, std::vector<double>{7.0});
  return ds;
}

TEST(LabelledDataset, ShapesAndNamesAreChecked) {
  LabelledDataset ds = small();
  EXPECT_THROW(ds.add("bad", {"omega", "dof"}, std::vector<double>(5, 0.0)), Error) << "5 values for 2 x 3";
  EXPECT_THROW(ds.add("bad", {"frequency"}, std::vector<double>(2, 0.0)), Error) << "unknown dimension";
  EXPECT_THROW(ds.add("force", {"omega"}, std::vector<double>(2, 0.0)), Error) << "name taken";
  EXPECT_THROW(ds.add_dimension("omega", 4), Error) << "dimension twice";
  EXPECT_EQ(ds.size("dof"), 3u);
  EXPECT_THROW((void)ds.size("speed"), Error);
}

TEST(LabelledDataset, CoordinatesByXarraysRule) {
  const LabelledDataset ds = small();
  // A coordinate belongs to a variable whose dims contain all of its own.
  EXPECT_EQ(ds.coordinates_of(*ds.find("force")), (std::vector<std::string>{"g", "period", "by_dof"}));
  EXPECT_EQ(ds.coordinates_of(*ds.find("mass")), (std::vector<std::string>{"g"}));
  EXPECT_TRUE(ds.is_dimension("omega"));
  EXPECT_FALSE(ds.is_dimension("period"));
  EXPECT_EQ(ds.find("speed"), nullptr);
}

TEST(LabelledDataset, DimensionsRememberWhereTheyWereAdded) {
  LabelledDataset ds = small();
  ds.add_dimension("late", 1);
  EXPECT_EQ(ds.dimensions()[0].variables_before, 0u);
  EXPECT_EQ(ds.dimensions()[2].variables_before, ds.variables().size());
}

}  // namespace
}  // namespace seastrip::io
