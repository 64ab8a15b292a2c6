add_library(seakeep_waves
  src/spectrum.cpp
  src/spreading.cpp
  src/statistics.cpp
  src/transfer_function.cpp
  src/response_spectrum.cpp
  src/realisation.cpp
  src/synthesis.cpp
  src/deterministic.cpp
  src/explosion.cpp)
add_library(seakeep::waves ALIAS seakeep_waves)
target_include_directories(seakeep_waves PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(seakeep_waves PUBLIC seakeep::core)
seakeep_target_options(seakeep_waves)
