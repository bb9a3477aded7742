# Every .cpp of the folder: the section methods (half-circle, Lewis/Ursell-Tasai,
# Frank close-fit) are written side by side, and a glob keeps their lists apart.
file(GLOB seastrip_section_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
seastrip_module(section SOURCES ${seastrip_section_sources} DEPENDS seastrip_geometry seastrip_wave)
# No fused multiply-adds (the vector clones round as the baseline: vector_clones.hpp);
# no errno from the math functions and no floating-point traps assumed (neither is
# used; with them a square root is a call and a comparison a branch, which keep
# loops such as the E1 batch's classification from vectorising). None of the three
# changes a result.
target_compile_options(seastrip_section PRIVATE $<$<CXX_COMPILER_ID:GNU>:-ffp-contract=off -fno-math-errno -fno-trapping-math>)
