# Nonlinear time-domain craft simulation (issue 18): docs/simulation.md.
add_library(seakeep_timedomain
  src/rigid_body.cpp
  src/wave_field.cpp
  src/explosion_field.cpp
  src/sidehulls.cpp
  src/fan_network.cpp
  src/cushion_dynamics.cpp
  src/craft_model.cpp
  src/simulator.cpp
  src/vehicle_waves.cpp)
add_library(seakeep::timedomain ALIAS seakeep_timedomain)
target_include_directories(seakeep_timedomain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(seakeep_timedomain PUBLIC seakeep::cushion seakeep::strip seakeep::waves seakeep::acv_kernel seakeep::core Eigen3::Eigen
                                         PRIVATE Boost::headers)
seakeep_target_options(seakeep_timedomain)
