# diagnostics: the engine-independent arithmetic of the LAMMPS/LIGGGHTS
# styles (Bagnold slabs, contacts and coordination, the force ratio, the
# Silbert contact set-up, style arguments). No engine header: both adapters in
# plugin/ and the unit tests (tests/diagnostics) use it as it is.
bagnold_library(diagnostics SOURCES
  src/contacts.cpp src/silbert_setup.cpp src/slab.cpp src/slab_json.cpp src/slab_output.cpp
  src/shear.cpp src/slab_recorder.cpp src/statistics.cpp src/style_args.cpp src/verlet_collision.cpp)
# silbert_setup: the contact from the theory library (bagnold/silbert in both engines).
target_link_libraries(bagnold_diagnostics PUBLIC bagnold::schema bagnold::theory
                      PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
