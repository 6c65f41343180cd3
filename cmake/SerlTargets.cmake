# Compile options for serl's own targets only (dependencies keep theirs).
add_library(serl_build_options INTERFACE)
target_compile_options(serl_build_options INTERFACE -Wall -Wextra)
if(SERL_NATIVE)
  target_compile_options(serl_build_options INTERFACE -march=native)
  # GCC 12.2's own avx512fintrin.h trips its (maybe-)uninitialized analysis when Eigen is
  # inlined with AVX-512 (GCC bug 105593, fixed in 12.3); the warnings are about GCC's header,
  # not our code. Keep them on everywhere else.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3)
    target_compile_options(serl_build_options INTERFACE -Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
endif()

# serl_library(NAME folder SOURCES ... DEPS ...): one library per top-level folder, public
# headers under <folder>/include/serl/<folder>/, alias serl::<folder>.
function(serl_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(serl_${name} ${ARG_SOURCES})
  add_library(serl::${name} ALIAS serl_${name})
  target_include_directories(serl_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(serl_${name} PUBLIC ${ARG_PUBLIC_DEPS}
                        PRIVATE serl_build_options ${ARG_PRIVATE_DEPS})
endfunction()
