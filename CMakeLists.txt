cmake_minimum_required(VERSION 3.20)
# C is needed by find_package(HDF5 COMPONENTS C CXX).
project(repose VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(REPOSE_NATIVE "Optimise for the CPU of the build machine" ON)
option(REPOSE_TESTS "Build the unit tests" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GSL REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# The command line (libcli11-dev): a maintained parser gives --opt=value, options in any order and
# generated help, which a hand-written one would have to grow one case at a time.
find_package(CLI11 2 REQUIRED CONFIG)

# What else a run's numbers depend on besides the sources: part of the simulation and
# measurement digests (engine/CMakeLists.txt).
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
set(toolchain "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\n"
    "build ${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}\n"
    "native ${REPOSE_NATIVE}\nEigen ${Eigen3_VERSION}\nGSL ${GSL_VERSION}\nHDF5 ${HDF5_VERSION}\n")
if(REPOSE_NATIVE)
  # -march=native means a different instruction set (FMA, vector width) on another CPU.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target
                  OUTPUT_VARIABLE native_target ERROR_QUIET)
  list(APPEND toolchain "${native_target}")
endif()
string(JOIN "" toolchain ${toolchain})
file(WRITE ${PROJECT_BINARY_DIR}/generated/toolchain.txt.new "${toolchain}")
file(COPY_FILE ${PROJECT_BINARY_DIR}/generated/toolchain.txt.new
     ${PROJECT_BINARY_DIR}/generated/toolchain.txt ONLY_IF_DIFFERENT)

add_subdirectory(engine)

if(REPOSE_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  file(GLOB_RECURSE REPOSE_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/unit/*.cpp)
  add_executable(repose_tests ${REPOSE_TEST_SOURCES})
  target_link_libraries(repose_tests PRIVATE repose_setup repose_measure repose_calib
                                             repose_audit repose_dem repose_common Catch2::Catch2)
  target_include_directories(repose_tests PRIVATE ${REPOSE_PRIVATE_INCLUDES}
                                                 ${PROJECT_SOURCE_DIR}/tests/unit)
  target_compile_definitions(repose_tests PRIVATE
    REPOSE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    REPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    REPOSE_BINARY="$<TARGET_FILE:repose>")
  add_dependencies(repose_tests repose)
  catch_discover_tests(repose_tests)
  add_test(NAME source_identity COMMAND bash ${PROJECT_SOURCE_DIR}/tests/build/test_source_identity.sh)
  # A ';' in a test name makes CTest run nothing under that name and call it passed.
  add_test(NAME test_case_names
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/build/test_case_names.py)
  # Every input family's bad cases (tests/corpus/README.md): exit 2, file and field named,
  # nothing written; python3-h5py writes and mutates its state files, Snakemake checks the
  # workflow config.
  add_test(NAME input_corpus
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/corpus/run_corpus.py
                   --engine $<TARGET_FILE:repose>)
endif()
