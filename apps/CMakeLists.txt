# The top floor, one library per room, arrows one way:
#   io ← evaluation ← training;  io ← experiments;  io, evaluation ← figures;  all ← cli;
#   io, evaluation ← python (the Python module).
add_subdirectory(io)
add_subdirectory(evaluation)
add_subdirectory(training)
add_subdirectory(experiments)
add_subdirectory(figures)
add_subdirectory(cli)
add_subdirectory(python)
