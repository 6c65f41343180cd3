# Compile options for serl's own targets only (dependencies keep theirs).
add_library(serl_build_options INTERFACE)
target_compile_options(serl_build_options INTERFACE -Wall -Wextra)
# Eigen puts its matrix-product blocking buffers on the stack below this size and on the heap
# above; at the paper's layer sizes they reach a few hundred KiB, so raise the limit to keep the
# MLP hot loop allocation-free (tests/agents/mlp_test.cc counts). Same value in every target.
target_compile_definitions(serl_build_options INTERFACE EIGEN_STACK_ALLOCATION_LIMIT=2097152)
if(SERL_NATIVE)
  target_compile_options(serl_build_options INTERFACE -march=native)
  # GCC 12.2 misreads its own avx512fintrin.h when Eigen is inlined with AVX-512: the
  # _mm512_undefined_* idiom trips (maybe-)uninitialized (GCC bug 105593, fixed in 12.3), and
  # Eigen's masked partial-packet loads of small fixed vectors trip array-bounds. The warnings
  # are about GCC's header, not our code; they stay on in every other build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3)
    target_compile_options(serl_build_options INTERFACE
      -Wno-uninitialized -Wno-maybe-uninitialized -Wno-array-bounds)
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
