# What the plugin build reads from a LAMMPS tree (plugin/lammps/CMakeLists.txt).

# bagnold_lammps_tree_version(SRC DATE TEXT): the version of the LAMMPS source
# tree SRC (its src/): DATE = YYYYMMDD, as lammps_version() returns it; TEXT =
# LAMMPS_VERSION of src/version.h ("4 Feb 2025").
function(bagnold_lammps_tree_version src out_date out_text)
  if(NOT EXISTS "${src}/version.h")
    message(FATAL_ERROR "LAMMPS source tree ${src}: no version.h (expected LAMMPS' src/ folder)")
  endif()
  file(STRINGS "${src}/version.h" _line REGEX "^#define LAMMPS_VERSION \"")
  if(NOT _line MATCHES "\"([0-9]+) ([A-Z][a-z][a-z]) ([0-9][0-9][0-9][0-9])\"")
    message(FATAL_ERROR "LAMMPS source tree ${src}: version.h has no LAMMPS_VERSION \"D Mon YYYY\" (found '${_line}')")
  endif()
  set(_day ${CMAKE_MATCH_1})
  set(_mon ${CMAKE_MATCH_2})
  set(_year ${CMAKE_MATCH_3})
  set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND _months ${_mon} _m)
  if(_m LESS 0)
    message(FATAL_ERROR "LAMMPS source tree ${src}: month '${_mon}' of LAMMPS_VERSION is not Jan..Dec")
  endif()
  math(EXPR _date "${_year} * 10000 + (${_m} + 1) * 100 + ${_day}")
  set(${out_date} ${_date} PARENT_SCOPE)
  set(${out_text} "${_day} ${_mon} ${_year}" PARENT_SCOPE)
endfunction()

# bagnold_lammps_tree(TREE SRC LMP SIZES): TREE is a LAMMPS CMake build tree
# (it has CMakeCache.txt) or a source tree (the folder with src/, or src/
# itself). SRC = its src/; LMP = the build's lmp ("" for a source tree or a
# build without one); SIZES = SMALLBIG, BIGBIG or SMALLSMALL, LAMMPS_SIZES of
# the build (SMALLBIG, LAMMPS' default, for a source tree): the plugin must
# use the integer sizes of the LAMMPS that loads it. A build tree must have
# what the plugin needs (shared library, MPI, GRANULAR, PLUGIN); a failing
# setting is named with its value.
function(bagnold_lammps_tree tree out_src out_lmp out_sizes)
  get_filename_component(tree "${tree}" ABSOLUTE)
  set(_lmp "")
  set(_sizes SMALLBIG)
  if(EXISTS "${tree}/CMakeCache.txt")
    load_cache("${tree}" READ_WITH_PREFIX _c_ lammps_SOURCE_DIR LAMMPS_SIZES BUILD_SHARED_LIBS BUILD_MPI
               PKG_GRANULAR PKG_PLUGIN)
    if(NOT _c_lammps_SOURCE_DIR)
      message(FATAL_ERROR "BAGNOLD_PLUGIN_LAMMPS: ${tree}/CMakeCache.txt has no lammps_SOURCE_DIR: "
                          "not a build tree of LAMMPS' CMake (cmake -S lammps/cmake)")
    endif()
    get_filename_component(_src "${_c_lammps_SOURCE_DIR}/../src" ABSOLUTE)
    foreach(_need BUILD_SHARED_LIBS BUILD_MPI PKG_GRANULAR PKG_PLUGIN)
      if(NOT _c_${_need})
        message(FATAL_ERROR "BAGNOLD_PLUGIN_LAMMPS: the LAMMPS build ${tree} has ${_need}='${_c_${_need}}'; "
                            "the plugin needs ${_need}=on (LAMMPS loads plugins into a shared, MPI build "
                            "with the GRANULAR and PLUGIN packages)")
      endif()
    endforeach()
    if(_c_LAMMPS_SIZES)
      string(TOUPPER "${_c_LAMMPS_SIZES}" _sizes)
    endif()
    if(EXISTS "${tree}/lmp")
      set(_lmp "${tree}/lmp")
    endif()
  elseif(EXISTS "${tree}/src/version.h")
    set(_src "${tree}/src")
  elseif(EXISTS "${tree}/version.h")
    set(_src "${tree}")
  else()
    message(FATAL_ERROR "BAGNOLD_PLUGIN_LAMMPS: ${tree} is neither a LAMMPS CMake build tree (CMakeCache.txt) "
                        "nor a LAMMPS source tree (src/version.h)")
  endif()
  if(NOT _sizes MATCHES "^(SMALLBIG|BIGBIG|SMALLSMALL)$")
    message(FATAL_ERROR "BAGNOLD_PLUGIN_LAMMPS: the LAMMPS build ${tree} has LAMMPS_SIZES='${_sizes}' "
                        "(valid: smallbig, bigbig, smallsmall)")
  endif()
  foreach(_header lammpsplugin.h GRANULAR/pair_gran_hooke_history.h fix_neigh_history.h fmt/format.h)
    if(NOT EXISTS "${_src}/${_header}")
      message(FATAL_ERROR "BAGNOLD_PLUGIN_LAMMPS: LAMMPS source ${_src} has no ${_header} "
                          "(the plugin needs LAMMPS' own src/, with the GRANULAR package)")
    endif()
  endforeach()
  set(${out_src} "${_src}" PARENT_SCOPE)
  set(${out_lmp} "${_lmp}" PARENT_SCOPE)
  set(${out_sizes} "${_sizes}" PARENT_SCOPE)
endfunction()
