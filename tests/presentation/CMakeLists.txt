seastrip_test(test_output_files SOURCES test_output_files.cpp LINK seastrip_presentation)
seastrip_test(test_report SOURCES test_report.cpp LINK seastrip_presentation)
target_compile_definitions(test_report PRIVATE SEASTRIP_CLI="$<TARGET_FILE:seastrip_cli>" SEASTRIP_CHROMIUM="/usr/bin/chromium")
add_dependencies(test_report seastrip_cli)
