# LIGGGHTS-ICE tests: GoogleTest unit tests of the physics kernels, and deck tests (Python,
# Debian's /usr/bin/python3) that run the package's liggghts serial and under mpirun.
find_package(GTest REQUIRED)
find_program(ICE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ICE_PYTHON)
  message(FATAL_ERROR "Debian's /usr/bin/python3 not found. Run scripts/setup.")
endif()

add_executable(test_ice_bond_kernel unit/test_ice_bond_kernel.cpp)
target_include_directories(test_ice_bond_kernel PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(test_ice_bond_kernel PRIVATE GTest::gtest_main Eigen3::Eigen)
# as the package (-Wno-psabi: GCC's note that the ABI of 32-byte vector arguments changed in
# GCC 4.6, harmless here: the SIMD batches never cross a library boundary)
target_compile_options(test_ice_bond_kernel PRIVATE -fno-math-errno -ffp-contract=off -Wno-psabi)
gtest_discover_tests(test_ice_bond_kernel)

add_executable(test_ice_wave_dispersion unit/test_ice_wave_dispersion.cpp)
target_include_directories(test_ice_wave_dispersion PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(test_ice_wave_dispersion PRIVATE GTest::gtest_main)
gtest_discover_tests(test_ice_wave_dispersion)

add_executable(test_ice_wave_transmission unit/test_ice_wave_transmission.cpp)
target_include_directories(test_ice_wave_transmission PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(test_ice_wave_transmission PRIVATE GTest::gtest_main Eigen3::Eigen)
gtest_discover_tests(test_ice_wave_transmission)

add_executable(test_ice_water_columns unit/test_ice_water_columns.cpp)
target_include_directories(test_ice_water_columns PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(test_ice_water_columns PRIVATE GTest::gtest_main Eigen3::Eigen PkgConfig::FFTW3)
gtest_discover_tests(test_ice_water_columns)

# ice_deck_test(NAME script.py [args...]): a Python deck test run from the repository root.
function(ice_deck_test name)
  add_test(NAME ${name} COMMAND ${ICE_PYTHON} ${ARGN} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "LIGGGHTS=$<TARGET_FILE:liggghts>;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    TIMEOUT 900)
endfunction()

ice_deck_test(styles_listed tests/test_styles_listed.py)
foreach(mode tension radii shear bend twist)
  ice_deck_test(two_particle_${mode} tests/test_two_particle.py ${mode})
endforeach()
ice_deck_test(two_particle_tension_mpi2 tests/test_two_particle.py tension --np 2)
foreach(check energy ranks restart quasi2d)
  ice_deck_test(elastic_plate_${check} tests/test_elastic_plate.py ${check})
endforeach()
ice_deck_test(fracture_plate tests/test_fracture_plate.py)
ice_deck_test(vtk_output tests/test_vtk_output.py)
ice_deck_test(timestep_check tests/test_timestep.py)
ice_deck_test(cantilever tests/test_cantilever.py)
ice_deck_test(tumbling tests/test_tumbling.py)
ice_deck_test(bond_edits tests/test_bond_edits.py)
ice_deck_test(errors tests/test_errors.py)
ice_deck_test(restart_truncated tests/test_restart_truncated.py)
ice_deck_test(full_disk tests/test_full_disk.py)
ice_deck_test(script_errors tests/test_script_errors.py)
ice_deck_test(packing tests/test_packing.py)
ice_deck_test(calibration tests/test_calibration.py)
ice_deck_test(servo tests/test_servo.py)
ice_deck_test(calibrate tests/test_calibrate.py)
ice_deck_test(heterogeneous tests/test_heterogeneous.py)
ice_deck_test(wave_field tests/test_wave_field.py)
ice_deck_test(energy_balance tests/test_energy_balance.py)
ice_deck_test(wave_bending tests/test_wave_bending.py)
foreach(check still ranks energy sea restart)
  ice_deck_test(free_wave_${check} tests/test_free_wave.py ${check})
endforeach()
ice_deck_test(wave_table tests/test_wave_table.py)
ice_deck_test(stability tests/test_stability.py)

# the ice-wave tool against the seed's Table 1 (h = 1 m, H = 100 m); bad options stop with a message
add_test(NAME ice_wave_tool COMMAND ${ICE_PYTHON} tests/test_ice_wave_tool.py WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(ice_wave_tool PROPERTIES ENVIRONMENT "ICE_WAVE=$<TARGET_FILE:ice-wave>")
