# FindSuiteSparse: the CHOLMOD sparse Cholesky of SuiteSparse, for Eigen's CholmodSupport.
# Debian 12 (SuiteSparse 5.12) ships headers in /usr/include/suitesparse and no CMake config, so
# this module finds the header and the libraries itself.
#
# Result: SuiteSparse_FOUND, SuiteSparse_CHOLMOD_INCLUDE_DIR, and the imported target
# SuiteSparse::CHOLMOD (cholmod with amd, camd, colamd, ccolamd, suitesparseconfig).
include(FindPackageHandleStandardArgs)

find_path(SuiteSparse_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(SuiteSparse_CHOLMOD_LIBRARY cholmod)
set(_suitesparse_deps amd camd colamd ccolamd suitesparseconfig)
set(_suitesparse_dep_vars)
foreach(_lib IN LISTS _suitesparse_deps)
  find_library(SuiteSparse_${_lib}_LIBRARY ${_lib})
  list(APPEND _suitesparse_dep_vars SuiteSparse_${_lib}_LIBRARY)
endforeach()

find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS SuiteSparse_CHOLMOD_LIBRARY SuiteSparse_CHOLMOD_INCLUDE_DIR ${_suitesparse_dep_vars})

if(SuiteSparse_FOUND AND NOT TARGET SuiteSparse::CHOLMOD)
  add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_CHOLMOD_INCLUDE_DIR}")
  set(_suitesparse_links)
  foreach(_lib IN LISTS _suitesparse_deps)
    list(APPEND _suitesparse_links "${SuiteSparse_${_lib}_LIBRARY}")
  endforeach()
  set_property(TARGET SuiteSparse::CHOLMOD PROPERTY INTERFACE_LINK_LIBRARIES "${_suitesparse_links}")
endif()
mark_as_advanced(SuiteSparse_CHOLMOD_INCLUDE_DIR SuiteSparse_CHOLMOD_LIBRARY ${_suitesparse_dep_vars})
