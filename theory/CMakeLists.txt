# theory: kinetic-theory coefficients, g_c models, restitution <-> damping,
# crossover stiffness. Depends on std only.
bagnold_library(theory SOURCES src/kinetic.cpp src/pair_distribution.cpp src/enskog.cpp src/contact.cpp)
