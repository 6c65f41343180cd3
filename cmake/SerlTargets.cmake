# Compile options for serl's own targets only (dependencies keep theirs).
add_library(serl_build_options INTERFACE)
# No floating-point contraction (a·b + c fused into one FMA where the compiler sees fit): the
# controller's arithmetic is then exactly what its source says, the same whether the
# instruction set has FMA or not, and an exported C++ header, which turns contraction off too
# (apps/io/policy_export.cc), computes the same bits (tests/apps/cli/
# controller_differential_test.cc). Eigen's matrix products call FMA explicitly and keep it.
target_compile_options(serl_build_options INTERFACE -Wall -Wextra -ffp-contract=off)
# How serl configures Eigen, part of its ABI: every target that includes serl's headers must
# see the same values, so serl::base carries them to serl's libraries and to the projects that
# use its installed package (a program built with other values corrupts the heap).
# Eigen puts its matrix-product blocking buffers on the stack below EIGEN_STACK_ALLOCATION_LIMIT
# and on the heap above; at the paper's layer sizes they reach a few hundred KiB, so the limit is
# raised to keep the MLP hot loop allocation-free (tests/agents/mlp_test.cc counts).
# Alignment is the widest vector of the instruction set serl is built for (64 bytes with
# AVX-512, 32 with AVX, 16 otherwise: Eigen's own default there), recorded so that a project
# using the installed package lays Eigen's objects out alike. It must not be more: with
# EIGEN_MAX_ALIGN_BYTES above the instruction set's own, GCC 12 at -O2 drops stores into
# fixed-size Eigen vectors (a Ceres Jet built as Jet(a, k) came out with a zero derivative;
# tests/kinematics/calibration_test.cc "the Jet derivatives ..." fails on an AVX2 machine).
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_QUIET ON)
if(SERL_NATIVE)
  set(CMAKE_REQUIRED_FLAGS -march=native)
endif()
check_cxx_source_compiles("#ifndef __AVX512F__\n#error\n#endif\nint main() {}" SERL_HAS_AVX512)
check_cxx_source_compiles("#ifndef __AVX__\n#error\n#endif\nint main() {}" SERL_HAS_AVX)
unset(CMAKE_REQUIRED_FLAGS)
if(SERL_HAS_AVX512)
  set(SERL_EIGEN_ALIGN_BYTES 64)
elseif(SERL_HAS_AVX)
  set(SERL_EIGEN_ALIGN_BYTES 32)
else()
  set(SERL_EIGEN_ALIGN_BYTES 16)
endif()
add_library(serl_eigen_abi INTERFACE)
set_target_properties(serl_eigen_abi PROPERTIES EXPORT_NAME eigen_abi)
target_compile_definitions(serl_eigen_abi INTERFACE EIGEN_STACK_ALLOCATION_LIMIT=2097152
                                                    EIGEN_MAX_ALIGN_BYTES=${SERL_EIGEN_ALIGN_BYTES})
if(SERL_NATIVE)
  # The instruction set goes with the alignment to every target that includes serl's headers,
  # a project using the installed package included.
  target_compile_options(serl_eigen_abi INTERFACE -march=native)
  # GCC 12.2 misreads its own avx512fintrin.h when Eigen is inlined with AVX-512: the
  # _mm512_undefined_* idiom trips (maybe-)uninitialized (GCC bug 105593, fixed in 12.3), and
  # Eigen's masked partial-packet loads of small fixed vectors trip array-bounds. The warnings
  # are about GCC's header, not our code; they stay on in every other build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3)
    target_compile_options(serl_build_options INTERFACE
      -Wno-uninitialized -Wno-maybe-uninitialized -Wno-array-bounds)
  endif()
endif()

# The sanitizer and fuzz builds (CMakePresets.json "sanitize" and "fuzz"): serl's own code
# instrumented, a finding stops the program (no recovery), frames kept for the reports.
if(SERL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SERL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(SERL_SANITIZE ON)
  target_compile_options(serl_build_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
set(serl_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all
                    -fno-omit-frame-pointer)
if(SERL_SANITIZE)
  target_compile_options(serl_build_options INTERFACE ${serl_sanitizers})
  target_link_options(serl_build_options INTERFACE ${serl_sanitizers})
endif()
# The sanitized text loaders of every other build (apps/io/CMakeLists.txt) carry the same flags
# themselves; -O1 is what the sanitizers' documentation recommends, and the instrumented files
# compile in a fraction of -O3's time.
if(SERL_SANITIZED_LOADERS)
  add_library(serl_loader_sanitizers INTERFACE)
  target_compile_options(serl_loader_sanitizers INTERFACE ${serl_sanitizers} -O1)
  target_link_options(serl_loader_sanitizers INTERFACE ${serl_sanitizers})
endif()

# serl_library(NAME folder SOURCES ... DEPS ...): one library per top-level folder, public
# headers under <folder>/include/serl/<folder>/, alias serl::<folder>.
function(serl_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(serl_${name} ${ARG_SOURCES})
  add_library(serl::${name} ALIAS serl_${name})
  # serl::<name> in an installed package too (cmake/serlConfig.cmake).
  set_target_properties(serl_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(serl_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(serl_${name} PUBLIC ${ARG_PUBLIC_DEPS}
                        PRIVATE serl_build_options ${ARG_PRIVATE_DEPS})
endfunction()
