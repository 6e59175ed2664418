add_library(bagnold_theory
  src/kinetic.cpp
  src/pair_distribution.cpp
  src/enskog.cpp
  src/contact.cpp)
add_library(bagnold::theory ALIAS bagnold_theory)
target_include_directories(bagnold_theory PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(bagnold_theory PUBLIC cxx_std_17)
set_target_properties(bagnold_theory PROPERTIES POSITION_INDEPENDENT_CODE ON)
bagnold_warnings(bagnold_theory)
