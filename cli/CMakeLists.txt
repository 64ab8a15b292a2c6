find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
# The CLI's own logic (case files, wiring of the parts) as a library, so tests can reach it.
add_library(seakeep_cli_lib STATIC
  src/args.cpp
  src/case_file.cpp
  src/rao_job.cpp
  src/roll_damping_model.cpp
  src/hull_to_strip.cpp
  src/hull_source.cpp
  src/lewis_hull.cpp
  src/output.cpp
  src/progress.cpp
  src/rao_tables.cpp
  src/foil_case.cpp
  src/foil_job.cpp)
add_library(seakeep::cli_lib ALIAS seakeep_cli_lib)
target_include_directories(seakeep_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(seakeep_cli_lib PUBLIC seakeep::strip seakeep::foils seakeep::hullgen seakeep::waves seakeep::core PRIVATE tomlplusplus::tomlplusplus)
seakeep_target_options(seakeep_cli_lib)

add_executable(seakeep
  src/main.cpp
  src/cmd_hull.cpp
  src/cmd_hull_fair.cpp
  src/hull_input.cpp
  src/cmd_rao.cpp
  src/cmd_section2d.cpp
  src/cmd_waves.cpp
  src/cmd_kernel.cpp
  src/cmd_timeseries.cpp
  src/spectrum_options.cpp
  src/cmd_compare.cpp)
find_package(nlohmann_json 3.11 REQUIRED)
target_link_libraries(seakeep PRIVATE seakeep::cli_lib CLI11::CLI11 seakeep::waves nlohmann_json::nlohmann_json)
target_link_libraries(seakeep PRIVATE seakeep::acv_kernel_config seakeep::acv_kernel seakeep::compare)
seakeep_target_options(seakeep)
