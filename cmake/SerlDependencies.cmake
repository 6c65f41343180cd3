# Every dependency comes from a Debian package (see README, "Dependencies").
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

# ODE is built in one precision and its headers must be compiled in the same one; Debian's is
# double. Read it from ode.pc rather than assume it, and refuse a mismatch at configure time.
pkg_get_variable(SERL_ODE_PRECISION ode precision)
if(NOT SERL_ODE_PRECISION STREQUAL "dDOUBLE")
  message(FATAL_ERROR "serl needs ODE in double precision; ode.pc says '${SERL_ODE_PRECISION}'")
endif()

if(SERL_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()
# Sweeps across machines: OpenMPI (MPI::MPI_CXX), used only by `serl sweep` under mpirun/srun.
find_package(MPI REQUIRED COMPONENTS CXX)
