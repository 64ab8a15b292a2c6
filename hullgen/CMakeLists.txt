seakeep_part(hullgen
  SOURCES
  src/hull.cpp
  src/hydrostatics.cpp
  src/offsets_io.cpp
  src/parametric.cpp
  src/sections.cpp
  src/text_tokens.cpp
  src/native_offsets.cpp
  src/pdstrip_offsets.cpp
  src/offsets_file.cpp
  src/bspline_basis.cpp
  src/fairing.cpp
  src/sparse_cholesky.cpp
  src/demihull_pair.cpp
  PUBLIC_LIBS seakeep::core)
# Fairing's sparse Cholesky: SuiteSparse CHOLMOD, PRIVATE (its headers only in src/sparse_cholesky.cpp).
find_package(SuiteSparse REQUIRED)
target_link_libraries(seakeep_hullgen PRIVATE SuiteSparse::CHOLMOD)
