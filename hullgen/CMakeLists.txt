add_library(seakeep_hullgen
  src/hull.cpp
  src/hydrostatics.cpp
  src/offsets_io.cpp
  src/parametric.cpp
  src/sections.cpp)
add_library(seakeep::hullgen ALIAS seakeep_hullgen)
target_include_directories(seakeep_hullgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(seakeep_hullgen PUBLIC seakeep::core)
seakeep_target_options(seakeep_hullgen)
