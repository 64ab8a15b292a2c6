seakeep_part(hullgen
  SOURCES
  src/hull.cpp
  src/hydrostatics.cpp
  src/offsets_io.cpp
  src/parametric.cpp
  src/sections.cpp
  PUBLIC_LIBS seakeep::core)
