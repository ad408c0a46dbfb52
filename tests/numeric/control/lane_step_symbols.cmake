# The test lane_step_isa_objects_share_nothing (tests/CMakeLists.txt): the objects of
# numeric/control/lane_step_isa.cpp, compiled for AVX2 and AVX-512, may define only their entries
# (run_lanes_*, lanes_of_*) and the generated kernels' lane functions (which carry their own
# target attribute, so every copy is the same code). Any other external or weak symbol is code
# compiled for an instruction set that the linker could pick for a caller on a processor without
# it. It must fail on such a symbol: the "offender" object below defines an inline function.
#   cmake -DNM=nm -DOBJECTS="a.o;b.o" [-DOFFENDER=c.o] -P lane_step_symbols.cmake
set(allowed "^(ppfxt::numeric::lanes::(run_lanes|lanes_of)_avx(2|512)\\(|ppfxt::generated::eta_[a-z0-9_]+_v[48]\\(|DW\\.ref\\.__gxx_personality_v0$)")
function(shared_symbols object out)
  execute_process(COMMAND ${NM} -C --defined-only ${object} OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} failed on ${object}")
  endif()
  string(REPLACE "\n" ";" lines "${text}")
  set(bad "")
  foreach(line IN LISTS lines)
    # External (T, D, B, R), weak (W, V) and unique (u) definitions; local ones are lower case.
    if(line MATCHES "^[0-9a-f]+ [TDBRWVu] (.*)$")
      set(name "${CMAKE_MATCH_1}")
      if(NOT name MATCHES "${allowed}")
        list(APPEND bad "${name}")
      endif()
    endif()
  endforeach()
  set(${out} "${bad}" PARENT_SCOPE)
endfunction()

set(count 0)
foreach(object IN LISTS OBJECTS)
  shared_symbols(${object} bad)
  if(bad)
    list(JOIN bad "\n  " shown)
    message(FATAL_ERROR "${object} defines symbols other code could bind to:\n  ${shown}")
  endif()
  math(EXPR count "${count} + 1")
endforeach()
if(count EQUAL 0)
  message(FATAL_ERROR "no lane-step object given")
endif()
if(OFFENDER)
  shared_symbols(${OFFENDER} bad)
  if(NOT bad)
    message(FATAL_ERROR "the check passed ${OFFENDER}, which defines an inline function")
  endif()
endif()
message(STATUS "${count} lane-step objects define only their entries and the lane kernels")
