seakeep_part(waves
  SOURCES
  src/spectrum.cpp
  src/spreading.cpp
  src/statistics.cpp
  src/transfer_function.cpp
  src/response_spectrum.cpp
  src/realisation.cpp
  src/synthesis.cpp
  src/parallel_records.cpp
  src/deterministic.cpp
  src/explosion.cpp
  src/explosion_history.cpp
  src/mean_added_resistance.cpp
  PUBLIC_LIBS seakeep::core
  PRIVATE_LIBS Eigen3::Eigen)
