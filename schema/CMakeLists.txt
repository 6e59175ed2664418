# schema: what a result is, in std only: one Estimate and its block-error
# model, one Status, and the typed summaries of an ED run and of a chute with
# their field tables. Every route writes and reads its results through it;
# the ED engine and the LAMMPS styles may depend on it without touching theory.
bagnold_library(schema SOURCES src/estimate.cpp src/format.cpp src/status.cpp src/summary.cpp)
