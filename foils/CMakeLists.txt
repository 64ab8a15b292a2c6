seakeep_part(foils
  SOURCES
  src/foil_element.cpp
  src/theodorsen.cpp
  src/span_integrals.cpp
  src/viscous.cpp
  src/foil_terms.cpp
  PUBLIC_LIBS seakeep::core)
