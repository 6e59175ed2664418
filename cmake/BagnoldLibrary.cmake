# bagnold_library(<name> <room> SOURCES ...): the library of one room,
# bagnold_<name> with the alias bagnold::<name>, its public headers in
# <room>/include (installed under include/), C++17, position independent (the
# LAMMPS plugin links it into a shared object) and the project's warnings.
function(bagnold_library name)
  cmake_parse_arguments(L "" "INCLUDE" "SOURCES" ${ARGN})
  if(NOT L_INCLUDE)
    set(L_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  endif()
  add_library(bagnold_${name} ${L_SOURCES})
  add_library(bagnold::${name} ALIAS bagnold_${name})
  target_include_directories(bagnold_${name} PUBLIC
    $<BUILD_INTERFACE:${L_INCLUDE}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(bagnold_${name} PUBLIC cxx_std_17)
  set_target_properties(bagnold_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  bagnold_warnings(bagnold_${name})
endfunction()
