# The engine, one static library per part (docs/architecture.md):
#   common          errors, JSON and HDF5 reading, atomic files, the engine's identity
#   dem             the DEM core: contact models, clumps, walls, solver, insertion, run files,
#                   results
#   measure_config  the "measure" block of a container file, which prepare checks and measure
#                   reads
#   measure         heap measurement: the slice method, envelopes, flank fits
#   setup           what assembles a run: containers, candidate effects, varieties, kernel shapes
#   calib           calibration statistics and the discrepancy analysis
#   audit           manifests, digests, the audit of a results tree
# and the `repose` command (app/), which links them all.
include(${PROJECT_SOURCE_DIR}/cmake/repose_part.cmake)

# What a run's numbers, and a measurement's, depend on besides the sources: part of their digests.
set(SOURCE_IDENTITY_CPP ${PROJECT_BINARY_DIR}/generated/source_identity.cpp)
add_custom_target(repose_source_identity
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${SOURCE_IDENTITY_CPP}
          -DTOOLCHAIN=${PROJECT_BINARY_DIR}/generated/toolchain.txt
          -DLISTS=${PROJECT_BINARY_DIR}/generated/digest
          -P ${PROJECT_SOURCE_DIR}/cmake/source_identity.cmake
  BYPRODUCTS ${SOURCE_IDENTITY_CPP}
  COMMENT "Hashing the engine sources")
add_library(repose_identity STATIC ${SOURCE_IDENTITY_CPP})
add_dependencies(repose_identity repose_source_identity)

repose_part(repose_common common
  LIBS repose_identity Eigen3::Eigen fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json
       OpenMP::OpenMP_CXX GSL::gsl ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
target_include_directories(repose_common PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(repose_common PUBLIC REPOSE_VERSION="${PROJECT_VERSION}"
  ${HDF5_DEFINITIONS} PRIVATE REPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# GCC 12 reports false positives inside Eigen's AVX code paths in every file that uses Eigen.
target_compile_options(repose_common PUBLIC -Wno-maybe-uninitialized)
if(REPOSE_NATIVE)
  target_compile_options(repose_common PUBLIC -march=native)
endif()

repose_part(repose_dem dem PARTS repose_common)
repose_part(repose_measure_config measure_config PARTS repose_common)
repose_part(repose_measure measure PARTS repose_measure_config repose_common)
repose_part(repose_setup setup PARTS repose_dem repose_measure_config repose_common)
repose_part(repose_calib calib PARTS repose_common)
# SHA-256 for `repose audit` (libssl-dev's EVP): a vetted digest, not a hand-written one.
repose_part(repose_audit audit PARTS repose_common LIBS OpenSSL::Crypto)

set(app ${CMAKE_CURRENT_SOURCE_DIR}/app)
set(command_frame ${app}/main.cpp ${app}/command.hpp ${app}/command_line.cpp
                  ${app}/command_line.hpp)
# The prepare, simulate and variety-check jobs track this one: what a run file and a run's result
# depend on.
repose_digest(simulation PARTS repose_setup repose_dem
  FILES ${command_frame} ${app}/cmd_prepare.cpp ${app}/cmd_simulate.cpp ${app}/cmd_variety.cpp)
# The measure jobs track this one.
repose_digest(measurement PARTS repose_measure FILES ${command_frame} ${app}/cmd_measure.cpp)

file(GLOB REPOSE_APP_SOURCES CONFIGURE_DEPENDS ${app}/*.cpp)
add_executable(repose ${REPOSE_APP_SOURCES})
# build/repose, where the workflow, the scripts and the docs expect it.
set_target_properties(repose PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(repose PRIVATE repose_setup repose_measure repose_calib repose_audit
                                     repose_dem repose_common CLI11::CLI11)
# repose bench drives the inserter directly.
target_include_directories(repose PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/dem/src)
# repose experiments forwards to scripts/experiments.py of this checkout.
target_compile_definitions(repose PRIVATE REPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(repose PRIVATE -Wall -Wextra)

# Every part's private headers, for the unit tests that check a sub-model on its own.
set(REPOSE_PRIVATE_INCLUDES "")
foreach(part common dem measure_config measure setup calib audit)
  list(APPEND REPOSE_PRIVATE_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/${part}/src)
endforeach()
set(REPOSE_PRIVATE_INCLUDES ${REPOSE_PRIVATE_INCLUDES} PARENT_SCOPE)
