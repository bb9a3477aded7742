#pragma once
// The parsers seastrip reads hostile bytes with, one entry point each, shared
// by the libFuzzer harnesses (fuzz_<target>.cpp, built with
// SEASTRIP_BUILD_FUZZERS) and the regression test of tests/fuzz, which runs
// the saved findings of tests/data/fuzz/<target>/ through the same code.
//
// run_target() feeds the bytes to the target's reader and then to what a run
// does next with its result (a mesh is checked, repaired, floated and sliced;
// an offset table lofted and sliced), and returns the error message a person
// would see, or "" when the input was accepted. An input may be refused only
// by an InputError that names the source; anything else (another exception, a
// message without the source, a NaN or Inf in what was accepted) is a broken
// contract and throws ContractViolation, which the harness lets escape so
// that libFuzzer reports it as a crash.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace seastrip::fuzz {

struct ContractViolation : std::logic_error {
  using std::logic_error::logic_error;
};

// case_yaml, offsets_seastrip, offsets_pdstrip, mesh_stl, mesh_obj, mesh_ply,
// mesh_gdf, mesh_dat, contour, scatter.
const std::vector<std::string>& target_names();

// `source` is the name the input is given in messages (a file name).
std::string run_target(std::string_view target, const std::string& bytes, const std::string& source);

}  // namespace seastrip::fuzz
