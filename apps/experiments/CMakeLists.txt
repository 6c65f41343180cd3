# Sweeps: many training runs as child `serl train` processes, locally or under MPI (private).
serl_library(experiments
  SOURCES sweep.cc sweep_mpi.cc
  PRIVATE_DEPS serl::io MPI::MPI_CXX)
