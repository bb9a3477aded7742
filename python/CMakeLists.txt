# The Python package: a pybind11 extension (seastrip._seastrip) over the
# workflow and presentation layers, and the pure-Python package around it
# (python/seastrip). Both land in ${PROJECT_BINARY_DIR}/python/seastrip, so
#   PYTHONPATH=build/release/python /usr/bin/python3 -c "import seastrip"
# works from the build tree; `cmake --install` puts the package into
# ${CMAKE_INSTALL_PREFIX}/lib/python3/dist-packages (on Debian's sys.path for
# the default prefix /usr/local).
#
# The interpreter is Debian's /usr/bin/python3 unless Python_EXECUTABLE says
# otherwise: a python3 first on PATH (pyenv, a virtualenv) may not see
# Debian's numpy and xarray, and the extension must match the interpreter
# the tests run.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the package is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

set(package_dir ${PROJECT_BINARY_DIR}/python/seastrip)
pybind11_add_module(seastrip_python src/module.cpp)
set_target_properties(seastrip_python PROPERTIES OUTPUT_NAME _seastrip LIBRARY_OUTPUT_DIRECTORY ${package_dir}
                      BUILD_WITH_INSTALL_RPATH ON)  # system libraries only: nothing to rewrite at install
target_compile_definitions(seastrip_python PRIVATE SEASTRIP_VERSION="${PROJECT_VERSION}")
target_link_libraries(seastrip_python PRIVATE seastrip::seastrip nlohmann_json::nlohmann_json yaml-cpp fmt::fmt
                      seastrip_warnings)

file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seastrip/*.py)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()

include(GNUInstallDirs)
set(SEASTRIP_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE PATH
    "Where `cmake --install` puts the seastrip Python package (relative to the prefix)")
install(TARGETS seastrip_python LIBRARY DESTINATION ${SEASTRIP_PYTHON_INSTALL_DIR}/seastrip)
install(FILES ${package_sources} DESTINATION ${SEASTRIP_PYTHON_INSTALL_DIR}/seastrip)

if(SEASTRIP_BUILD_TESTS)
  # The pytest suite, through ctest like every other test (so the README's
  # test command and CI run it).
  add_test(NAME python_pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SEASTRIP_CLI=$<TARGET_FILE:seastrip_cli>;SEASTRIP_SOURCE_DIR=${PROJECT_SOURCE_DIR};SEASTRIP_BUILD_DIR=${PROJECT_BINARY_DIR}"
    TIMEOUT 900)
endif()
