# The command line: thin subcommands over the library, one file each
# (cmd_<name>.cpp defines add_<name>_command, listed in commands.hpp).
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(seastrip_cli main.cpp output.cpp ${command_sources})
set_target_properties(seastrip_cli PROPERTIES OUTPUT_NAME seastrip RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(seastrip_cli PRIVATE seastrip::seastrip CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt seastrip_warnings)
# Every library it needs is a system one: no RPATH to rewrite at install.
set_target_properties(seastrip_cli PROPERTIES BUILD_WITH_INSTALL_RPATH ON)
install(TARGETS seastrip_cli RUNTIME DESTINATION bin)
