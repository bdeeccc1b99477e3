# One GoogleTest executable per module (tests/cpp/<module>/*.cpp), each test registered with CTest
# under "<module>.<Suite>.<Test>".
add_library(nami_test_support INTERFACE)
target_include_directories(nami_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(nami_test_support INTERFACE nami::nami GTest::gtest GTest::gtest_main nami_compile_options)
# Where the tests find their reference tables and the shared real data (env vars of the same names
# override these at run time).
target_compile_definitions(nami_test_support INTERFACE
  NAMI_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/reference"
  NAMI_SHARED_DATA="${NAMI_SHARED_DATA_DIR}")

foreach(module core waves spectra response hydro bem ship simulate buoy io workflow cli)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(sources)
    add_executable(nami_tests_${module} ${sources})
    target_link_libraries(nami_tests_${module} PRIVATE nami_test_support)
    nami_unity_build(nami_tests_${module})
    target_include_directories(nami_tests_${module} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    set_target_properties(nami_tests_${module} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    gtest_discover_tests(nami_tests_${module}
      TEST_PREFIX "${module}."
      PROPERTIES LABELS "cpp;${module}"
      DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
# io's classic-header test writes its files with netCDF-C itself (a private dependency of nami).
target_link_libraries(nami_tests_io PRIVATE netCDF::netcdf)
