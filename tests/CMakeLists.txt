include(GoogleTest)
# This folder, for the function below: inside a function CMAKE_CURRENT_SOURCE_DIR
# is the caller's (tests/<module>), not this one.
set(SEASTRIP_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# seastrip_test(<name> SOURCES ... [LINK ...] [VALIDATION])
# VALIDATION tests are checks against published numbers: they carry the ctest
# label `validation` (run them alone with `ctest -L validation`); all others
# carry `unit`.
function(seastrip_test name)
  cmake_parse_arguments(T "VALIDATION" "" "SOURCES;LINK" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LINK} GTest::gtest GTest::gtest_main seastrip_warnings)
  target_include_directories(${name} PRIVATE ${SEASTRIP_TESTS_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    SEASTRIP_TEST_DATA="${SEASTRIP_TESTS_DIR}/data"
    SEASTRIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(T_VALIDATION)
    set(label validation)
  else()
    set(label unit)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

# SEASTRIP_TEST_MODULES restricts the test folders configured (e.g. "geometry;io"
# while working on those); empty, the default, means all of them.
set(SEASTRIP_TEST_MODULES "" CACHE STRING "Test folders to configure (empty: all)")
file(GLOB module_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${module_dirs})
  get_filename_component(module ${dir} NAME)
  if(SEASTRIP_TEST_MODULES AND NOT module IN_LIST SEASTRIP_TEST_MODULES)
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
