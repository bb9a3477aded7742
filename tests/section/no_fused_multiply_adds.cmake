# The section library's machine code, and the CLI's, have no fused multiply-add (FMA) instruction.
# Its vector clones (lib/seastrip/section/vector_clones.hpp) promise every
# machine the same bits as the x86-64 baseline, which has no FMA, and
# -ffp-contract=off (lib/seastrip/section/CMakeLists.txt) keeps GCC from
# contracting a * b + c. That flag does not cover everything: GCC 12's
# vectoriser recognises a complex multiply followed by an add on interleaved
# (re, im) pairs and emits vfmaddsub for it in the AVX-512 clone anyway (seen on
# a loop writing H = -a b and then Phi = H + ln(-z)). A clone that rounds once
# where the baseline rounds twice changes results in the last bit on machines
# that have AVX-512 only, so this scan fails on any such instruction.
#
# Both the section library and the CLI executable are read: the release build
# links with LTO, which generates the executable's code anew.
#
#   cmake -DOBJDUMP=... "-DFILES=libseastrip_section.a;seastrip" -P no_fused_multiply_adds.cmake
foreach(file IN LISTS FILES)
  execute_process(COMMAND ${OBJDUMP} -d --no-show-raw-insn ${file}
                  OUTPUT_VARIABLE code RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "objdump failed on ${file}: ${errors}")
  endif()
  string(LENGTH "${code}" length)
  if(length LESS 10000)
    message(FATAL_ERROR "objdump printed almost nothing for ${file} (${length} characters)")
  endif()
  # vfmadd132pd, vfnmsub231sd, vfmaddsub213pd, vfmsubadd...: every FMA form.
  string(REGEX MATCHALL "\n[ ]*[0-9a-f]+:[ \t]+v(fn?m(add|sub)(sub|add)?[0-9]+[ps][sdh])[^\n]*" fused "${code}")
  list(LENGTH fused count)
  if(count GREATER 0)
    list(SUBLIST fused 0 5 first)
    string(REPLACE ";" "" first "${first}")
    message(FATAL_ERROR "${file}: ${count} fused multiply-add instructions, e.g.:${first}\n"
                        "(a vector clone rounds differently from the baseline there; see this script's header)")
  endif()
  message(STATUS "${file}: no fused multiply-add instructions")
endforeach()
