# Every .cpp of the folder: the section methods (half-circle, Lewis/Ursell-Tasai,
# Frank close-fit) are written side by side, and a glob keeps their lists apart.
file(GLOB seastrip_section_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
seastrip_module(section SOURCES ${seastrip_section_sources} DEPENDS seastrip_geometry seastrip_wave)
target_compile_options(seastrip_section PRIVATE $<$<CXX_COMPILER_ID:GNU>:-ffp-contract=off>)
