# Close-fit (Frank) and its special functions.
seastrip_test(test_exponential_integral SOURCES test_exponential_integral.cpp LINK seastrip_section)
seastrip_test(test_closefit_green SOURCES test_closefit_green.cpp LINK seastrip_section)
seastrip_test(test_closefit SOURCES test_closefit.cpp LINK seastrip_section)
seastrip_test(test_closefit_validation SOURCES test_closefit_validation.cpp LINK seastrip_section VALIDATION)
seastrip_test(test_closefit_lewis SOURCES test_closefit_lewis.cpp LINK seastrip_section)
# Lewis forms and Ursell-Tasai (lewis.cpp), half-circle (half_circle.cpp).
seastrip_test(test_lewis_form SOURCES test_lewis_form.cpp LINK seastrip_section VALIDATION)
seastrip_test(test_lewis_radiation SOURCES test_lewis_radiation.cpp LINK seastrip_section VALIDATION)
seastrip_test(test_lewis_wave_force SOURCES test_lewis_wave_force.cpp LINK seastrip_section VALIDATION)
# The least squares against its earlier form (a regression reference, not validation).
seastrip_test(test_lewis_least_squares SOURCES test_lewis_least_squares.cpp LINK seastrip_section)
# The wave force interpolated between solutions, shared geometry against one by one.
seastrip_test(test_weighted_wave_force SOURCES test_weighted_wave_force.cpp LINK seastrip_section)
seastrip_test(test_half_circle SOURCES test_half_circle.cpp LINK seastrip_section)
# Asymmetric contours (full solve), twin hulls, submerged loops.
seastrip_test(test_closefit_multi SOURCES test_closefit_multi.cpp LINK seastrip_section)
seastrip_test(test_closefit_catamaran SOURCES test_closefit_catamaran.cpp LINK seastrip_strip)
# Finite depth: the Green function and the section solvers in water of finite depth.
seastrip_test(test_finite_depth_green SOURCES test_finite_depth_green.cpp LINK seastrip_section)
seastrip_test(test_closefit_depth SOURCES test_closefit_depth.cpp LINK seastrip_section)
seastrip_test(test_closefit_depth_validation SOURCES test_closefit_depth_validation.cpp LINK seastrip_section VALIDATION)
seastrip_test(test_section_depth SOURCES test_section_depth.cpp LINK seastrip_section)
# The vector clones round as the baseline: no fused multiply-add in the library's
# code nor in the CLI's (no_fused_multiply_adds.cmake). Only where the clones are built (GCC on
# x86-64 Linux; vector_clones.hpp) and objdump is there to read them.
find_program(SEASTRIP_OBJDUMP objdump)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND SEASTRIP_OBJDUMP)
  add_test(NAME section_library_has_no_fused_multiply_adds
           COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${SEASTRIP_OBJDUMP}
                   "-DFILES=$<TARGET_FILE:seastrip_section>;$<TARGET_FILE:seastrip_cli>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/no_fused_multiply_adds.cmake)
  set_tests_properties(section_library_has_no_fused_multiply_adds PROPERTIES LABELS unit)
endif()
