# schema: what a result is, in std only: one Estimate and its block-error
# model, one Status, and the typed summaries of an ED run and of a chute with
# their field tables. Every route writes and reads its results through it;
# the ED engine and the LAMMPS styles may depend on it without touching theory.
# Also the one atomic file writer every room writes through (atomic_file.hpp:
# std and POSIX, for its checked write, fsync and rename).
bagnold_library(schema SOURCES src/atomic_file.cpp src/blocking.cpp src/estimate.cpp src/format.cpp src/status.cpp src/summary.cpp)
