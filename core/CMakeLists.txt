add_library(seakeep_core
  src/atomic_file.cpp
  src/csv.cpp
  src/error.cpp
  src/expint.cpp
  src/frequency.cpp
  src/quadrature.cpp
  src/validate.cpp)
add_library(seakeep::core ALIAS seakeep_core)
target_include_directories(seakeep_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(seakeep_core PUBLIC Eigen3::Eigen Boost::headers)
seakeep_target_options(seakeep_core)
