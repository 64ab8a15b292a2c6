include(GoogleTest)

# seakeep_test(<name> SOURCES ... LIBS ... [LABELS ...] [ENVIRONMENT ...] [WHOLE]): one GoogleTest
# executable. Its tests are discovered after the build and registered one CTest test each, named
# <name>.<Suite>.<Test>, so that `ctest -j` spreads them (each runs in its own process). WHOLE
# registers the binary as ONE CTest test instead, for binaries whose tests share a fixture that
# is expensive to build per process (a hull's sectional database, a CLI run). LABELS slow marks
# tests too heavy for the sanitizer pass of CI; ENVIRONMENT is set for every test of the binary.
function(seakeep_test name)
  cmake_parse_arguments(ARG "WHOLE" "" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SEAKEEP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/unit/core/data"
    SEAKEEP_VALIDATION_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/validation/data"
    SEAKEEP_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
    SEAKEEP_CLI_PATH="$<TARGET_FILE:seakeep>")
  seakeep_target_options(${name})
  set(properties "")
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  if(ARG_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT "${ARG_ENVIRONMENT}")
  endif()
  if(ARG_WHOLE)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    if(properties)
      set_tests_properties(${name} PROPERTIES ${properties})
    endif()
  else()
    gtest_discover_tests(${name}
      TEST_PREFIX "${name}."
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      DISCOVERY_TIMEOUT 60
      NO_PRETTY_VALUES
      PROPERTIES ${properties})
  endif()
endfunction()

seakeep_test(core_tests
  SOURCES unit/core/expint_test.cpp unit/core/atomic_file_test.cpp unit/core/frequency_test.cpp unit/core/csv_test.cpp unit/core/toml_text_test.cpp
          unit/core/parallel_test.cpp unit/core/interpolate_test.cpp unit/core/fluid_modes_test.cpp
  LIBS seakeep::core)

seakeep_test(strip_tests
  SOURCES unit/strip/section_test.cpp unit/strip/frank_test.cpp unit/strip/frank_full_test.cpp unit/strip/roll_damping_test.cpp
          unit/strip/surge_test.cpp unit/strip/added_resistance_test.cpp unit/strip/radiation_memory_test.cpp
          validation/frank_semicircle_test.cpp validation/frank_irregular_test.cpp
  LIBS seakeep::strip)

seakeep_test(cli_tests
  SOURCES regression/section2d_cli_test.cpp regression/rao_cli_test.cpp regression/hull_cli_test.cpp
          regression/hull_offsets_cli_test.cpp regression/added_resistance_cli_test.cpp
          regression/validity_cli_test.cpp
  LIBS seakeep::core)
add_dependencies(cli_tests seakeep)

# seakeep.nc (issue 17): the netCDF output of `seakeep rao`, read back with the netCDF C library.
seakeep_test(netcdf_cli_tests
  SOURCES regression/netcdf_cli_test.cpp
  LIBS seakeep::core PkgConfig::NETCDF)
add_dependencies(netcdf_cli_tests seakeep)

seakeep_test(hullgen_tests
  SOURCES unit/hullgen/hydrostatics_test.cpp unit/hullgen/fairing_test.cpp unit/hullgen/offsets_formats_test.cpp
  LIBS seakeep::hullgen)
seakeep_test(lewis_hull_tests
  SOURCES unit/hullgen/lewis_hull_test.cpp
  LIBS seakeep::seakeeping)

# WHOLE: StripWigley's five tests share one sectional database (about 1.3 s CPU to build); one
# process per test would build it five times.
seakeep_test(strip_theory_tests
  SOURCES validation/strip_wigley_test.cpp validation/strip_journee_test.cpp validation/roll_damping_effect_test.cpp
          unit/strip/sectional_loads_test.cpp validation/added_resistance_wigley_test.cpp
  LIBS seakeep::seakeeping
  WHOLE)

seakeep_test(acv_kernel_tests
  SOURCES unit/acv_kernel/special_functions_test.cpp unit/acv_kernel/ks_physics_test.cpp
          unit/acv_kernel/kernel_table_test.cpp unit/acv_kernel/vehicle_waves_test.cpp
  LIBS seakeep::acv_kernel)
# Steady motion: closed field, the eps -> 0 limit of the fading memory and the C_R of the
# convolution field at eps = 4 (~14 s CPU on its own)
seakeep_test(acv_kernel_steady_tests
  SOURCES unit/acv_kernel/steady_motion_test.cpp
  LIBS seakeep::acv_kernel)
# Issue 6 acceptance (LABELS slow), in three binaries so that CTest runs the pieces side by side:
# three-method agreement, one test per (h, alpha); steady motion through the convolution (series
# kernel); the wave resistance of the convolution field over the cushion (FFT kernel slices).
seakeep_test(acv_kernel_methods_tests
  SOURCES unit/acv_kernel/ks_methods_test.cpp
  LIBS seakeep::acv_kernel
  LABELS slow)
seakeep_test(acv_kernel_steady_convolution_tests
  SOURCES unit/acv_kernel/steady_convolution_test.cpp
  LIBS seakeep::acv_kernel
  LABELS slow)
seakeep_test(acv_kernel_steady_resistance_tests
  SOURCES unit/acv_kernel/steady_wave_resistance_test.cpp
  LIBS seakeep::acv_kernel
  LABELS slow)

# waves (issue 7): unit, validation (seed 000 Tables 6-7, Cauchy-Poisson) and CLI contract tests
seakeep_test(waves_tests
  SOURCES unit/waves/spectrum_test.cpp unit/waves/response_spectrum_test.cpp unit/waves/synthesis_test.cpp
          unit/waves/explosion_test.cpp unit/waves/mean_added_resistance_test.cpp
  LIBS seakeep::waves)
seakeep_test(waves_validation_tests
  SOURCES validation/explosion_tables_test.cpp validation/cauchy_poisson_test.cpp
  LIBS seakeep::waves)
find_package(nlohmann_json 3.11 REQUIRED)
seakeep_test(waves_cli_tests
  SOURCES regression/waves_cli_test.cpp regression/timeseries_cli_test.cpp
  LIBS seakeep::core nlohmann_json::nlohmann_json)
add_dependencies(waves_cli_tests seakeep)

seakeep_test(kernel_cli_tests
  SOURCES regression/kernel_cli_test.cpp
  LIBS seakeep::acv_kernel seakeep::acv_kernel_config)
add_dependencies(kernel_cli_tests seakeep)

# hullgen meshes (issue 3, mesh half): STL/OBJ/OFF reading and checks, slicing, mesh hydrostatics, export
seakeep_test(hullgen_mesh_tests
  SOURCES unit/hullgen/mesh_test.cpp
  LIBS seakeep::hullgen)
seakeep_test(hull_mesh_cli_tests
  SOURCES regression/hull_mesh_cli_test.cpp
  LIBS seakeep::core)
add_dependencies(hull_mesh_cli_tests seakeep)
# compare (issue 8): conversions, measured-data reader, alignment and metrics, report (headless
# Chromium), and the command-line contract
seakeep_test(compare_tests
  SOURCES unit/compare/normalisation_test.cpp unit/compare/measured_test.cpp unit/compare/metrics_test.cpp
          unit/compare/report_test.cpp unit/compare/rao_figures_test.cpp regression/compare_cli_test.cpp
  LIBS seakeep::compare nlohmann_json::nlohmann_json
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_fontconfig.supp")
add_dependencies(compare_tests seakeep)

# Output integrity of the command line (issue 21): full disk, staging, standard output errors.
seakeep_test(integrity_cli_tests
  SOURCES regression/integrity_cli_test.cpp regression/messages_cli_test.cpp
  LIBS seakeep::compare
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_fontconfig.supp")
add_dependencies(integrity_cli_tests seakeep)

# foils (issue 5): Theodorsen/Sears against mpmath and the shared table, element terms by hand and
# by identity, the spanwise closed forms against quadrature (they include the part's src/ header).
seakeep_test(foils_tests
  SOURCES unit/foils/theodorsen_test.cpp unit/foils/foil_terms_test.cpp unit/foils/span_integrals_test.cpp
  LIBS seakeep::foils)
target_include_directories(foils_tests PRIVATE ${PROJECT_SOURCE_DIR}/foils/src)
seakeep_test(foils_validation_tests
  SOURCES validation/foil_strut_cw_test.cpp
  LIBS seakeep::foils seakeep::strip)
# WHOLE: HydrofoilExample's four tests share two `seakeep rao` runs (about 1.5 s CPU); one
# process per test would repeat them four times.
seakeep_test(foils_cli_tests
  SOURCES regression/foils_cli_test.cpp
  LIBS seakeep::core
  WHOLE)
add_dependencies(foils_cli_tests seakeep)
# sectional loads (issue 15): the loads.csv contract, free-free ends and symmetry through the CLI,
# convergence in stations and segments. WHOLE: WigleyLoads' tests share one `seakeep rao` run.
seakeep_test(loads_cli_tests
  SOURCES regression/loads_cli_test.cpp
  LIBS seakeep::core
  WHOLE)
add_dependencies(loads_cli_tests seakeep)

# seakeeping/ (the pipeline): case-file parser, frequency grid
seakeep_test(seakeeping_tests
  SOURCES unit/seakeeping/case_file_test.cpp unit/seakeeping/frequency_grid_test.cpp unit/seakeeping/loads_case_test.cpp
          unit/seakeeping/output_finite_test.cpp
  LIBS seakeep::seakeeping)
# cushion (SES and ACV cushions in the frequency domain): equilibrium against the seeds' numbers,
# impedance limits and identities, pumping and horizontal forces against quadrature, input checks.
seakeep_test(cushion_tests
  SOURCES unit/cushion/validation_test.cpp unit/cushion/equilibrium_test.cpp unit/cushion/impedance_test.cpp
          unit/cushion/pumping_test.cpp unit/cushion/seal_vent_skirt_test.cpp
  LIBS seakeep::cushion)
# cushion craft through `seakeep rao` (issue 13): the command-line contract, the seed craft's
# equilibria, bad input and no-equilibrium exits, long-wave limits and zero-speed reciprocity.
# WHOLE: CushionExamples' tests share one run of each shipped example.
seakeep_test(cushion_cli_tests
  SOURCES regression/cushion_cli_test.cpp
  LIBS seakeep::core
  WHOLE)
add_dependencies(cushion_cli_tests seakeep)
# The demihull-pair transform of SES sidehulls (an internal header of seakeeping/src).
target_sources(seakeeping_tests PRIVATE unit/seakeeping/demihull_pair_test.cpp unit/seakeeping/result_dataset_test.cpp)
# seaways (issue 14): short-term statistics and operability over RAO tables, and their commands
seakeep_test(seaway_tests
  SOURCES unit/seakeeping/seaway_statistics_test.cpp unit/seakeeping/operability_study_test.cpp unit/seakeeping/rao_tables_test.cpp
  LIBS seakeep::seakeeping)
# envelope (issue 18): criteria, decisions and the study on an analytic model
seakeep_test(envelope_tests
  SOURCES unit/seakeeping/envelope_test.cpp
  LIBS seakeep::seakeeping nlohmann_json::nlohmann_json)
# slow: the small SES envelope runs ten explosion simulations (~50 s CPU)
seakeep_test(envelope_cli_tests
  SOURCES regression/envelope_cli_test.cpp
  LIBS seakeep::core nlohmann_json::nlohmann_json
  LABELS slow
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_fontconfig.supp")
add_dependencies(envelope_cli_tests seakeep)
seakeep_test(seaway_cli_tests
  SOURCES regression/stats_cli_test.cpp regression/operability_cli_test.cpp regression/plot_cli_test.cpp
  LIBS seakeep::core nlohmann_json::nlohmann_json
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_fontconfig.supp")
add_dependencies(seaway_cli_tests seakeep)
# timedomain (issue 18): the nonlinear craft simulation against its exact limits and against the
# frequency-domain RAOs of the same case; the simulate command's contract.
seakeep_test(timedomain_tests
  SOURCES unit/timedomain/rigid_body_test.cpp unit/timedomain/calm_water_test.cpp
  LIBS seakeep::seakeeping seakeep::timedomain)
seakeep_test(timedomain_slow_tests
  SOURCES unit/timedomain/rao_agreement_test.cpp unit/timedomain/convergence_test.cpp unit/timedomain/vehicle_waves_test.cpp
          unit/timedomain/seed_findings_test.cpp
  LIBS seakeep::seakeeping seakeep::timedomain
  LABELS slow)
# slow: every shipped example case through `seakeep rao`, each output scanned for NaN/inf (issue 21)
seakeep_test(examples_finite_tests
  SOURCES regression/examples_finite_test.cpp
  LIBS seakeep::core
  LABELS slow
  WHOLE)
add_dependencies(examples_finite_tests seakeep)
seakeep_test(simulate_cli_tests
  SOURCES regression/simulate_cli_test.cpp
  LIBS seakeep::core
  WHOLE)
add_dependencies(simulate_cli_tests seakeep)
# the CLI's progress line and its estimate (issue 21)
seakeep_test(progress_tests
  SOURCES unit/cli/progress_test.cpp ${PROJECT_SOURCE_DIR}/cli/src/progress.cpp
  LIBS seakeep::core)
target_include_directories(progress_tests PRIVATE ${PROJECT_SOURCE_DIR}/cli/src)
