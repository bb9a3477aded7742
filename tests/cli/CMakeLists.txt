seastrip_test(test_cli SOURCES test_cli.cpp LINK seastrip_presentation nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE SEASTRIP_CLI="$<TARGET_FILE:seastrip_cli>")
add_dependencies(test_cli seastrip_cli)
