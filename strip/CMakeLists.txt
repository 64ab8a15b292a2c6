add_library(seakeep_strip
  src/frank.cpp
  src/frank_level.cpp
  src/green_deep.cpp
  src/section_database.cpp
  src/motions.cpp
  src/section_mesh.cpp
  src/section_offsets.cpp
  src/strip_theory.cpp
  src/section_shape.cpp)
add_library(seakeep::strip ALIAS seakeep_strip)
target_include_directories(seakeep_strip PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(seakeep_strip PUBLIC seakeep::core)
seakeep_target_options(seakeep_strip)
