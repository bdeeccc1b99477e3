# The library nami (namespace nami::), one folder per module; each folder adds its own sources.
add_library(nami)
add_library(nami::nami ALIAS nami)
target_include_directories(nami PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(nami PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(nami PUBLIC cxx_std_20)
target_link_libraries(nami
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus netCDF::netcdf ZLIB::ZLIB
          $<BUILD_INTERFACE:nami_compile_options>)
if(NAMI_HAVE_LAPACK)
  target_link_libraries(nami PRIVATE LAPACK::LAPACK)
  target_compile_definitions(nami PRIVATE NAMI_HAVE_LAPACK=1)
endif()
set_target_properties(nami PROPERTIES VERSION ${PROJECT_VERSION} EXPORT_NAME nami)
nami_unity_build(nami)

# Dependencies point one way: core <- waves <- spectra <- response; core <- waves <- hydro;
# spectra <- buoy; simulate and io sit above them.
# Each module folder's *.cpp (and detail/*.cpp) belong to the library: adding a file needs no edit here.
foreach(module core waves spectra response hydro bem ship simulate buoy io workflow)
  file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp
                                             ${CMAKE_CURRENT_SOURCE_DIR}/${module}/detail/*.cpp)
  target_sources(nami PRIVATE ${module_sources})
endforeach()

# The vector kernels (core/detail: the long-term statistics, the buoy estimators): -fno-math-errno lets GCC call glibc's vector exp (libmvec) in the
# loops marked `omp simd` (-fopenmp-simd: the pragma only, no OpenMP runtime); compiled on its own, outside
# the unity batches, so that the options stay in this file.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/core/detail/vector_kernels.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fopenmp-simd" SKIP_UNITY_BUILD_INCLUSION ON)

# The built-in default case of `nami run` (examples/semisub.toml), embedded as a string so that the binary
# runs it from anywhere; editing the example re-runs CMake.
set(nami_builtin_case ${PROJECT_SOURCE_DIR}/examples/semisub.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${nami_builtin_case})
file(READ ${nami_builtin_case} NAMI_BUILTIN_CASE_TEXT)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/nami_builtin_case.hpp
     CONTENT "// Generated from examples/semisub.toml by src/CMakeLists.txt: do not edit.\n#pragma once\nnamespace nami::workflow::detail {\ninline constexpr const char* builtin_semisub_case = R\"nami_case(@NAMI_BUILTIN_CASE_TEXT@)nami_case\";\n}\n"
     @ONLY)
target_include_directories(nami PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(nami PRIVATE NAMI_VERSION="${PROJECT_VERSION}")
