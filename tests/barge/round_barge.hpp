#pragma once
// The "round" barge the barge tests work by hand: L = 100, B = 20, D = 5,
// KG = 6, r = 7 (so z_G = KG - D = 1 m above the waterline), in water of
// rho = 1000 with g = 10, so the arithmetic in the tests' comments stays short.

#include "seastrip/barge/barge.hpp"

namespace seastrip::test {

inline Environment round_environment() { return Environment{1000.0, 10.0}; }

inline BargeParticulars round_barge() {
  BargeParticulars p;
  p.length = 100.0;
  p.breadth = 20.0;
  p.draft = 5.0;
  p.kg = 6.0;
  p.roll_gyration = 7.0;
  return p;
}

}  // namespace seastrip::test
