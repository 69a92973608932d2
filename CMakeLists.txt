cmake_minimum_required(VERSION 3.25)
project(sideslip VERSION 0.2.0 LANGUAGES CXX)  # the one version source (--version, result files)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SIDESLIP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SIDESLIP_BUILD_TESTS "Build the test suite" ON)
option(SIDESLIP_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(SIDESLIP_UNITY "Compile the CLI and each test folder as one translation unit each (OFF: one per file)" ON)
option(SIDESLIP_FUZZ "Build with clang, ASan + UBSan and fuzzer coverage: the sanitizer suite and the libFuzzer targets" OFF)

# Everything comes from the system (Debian packages): nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SIDESLIP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SIDESLIP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SIDESLIP_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  # One tree for the sanitizer suite and the fuzz targets (scripts/test, scripts/fuzz), so the core
  # compiles once for both. Coverage instrumentation everywhere (in the tests the sanitizer runtime
  # provides the coverage callbacks); the fuzzer driver is linked only into the fuzz targets. -O1 and
  # line tables only, as the sanitizers' and libFuzzer's documentation recommend: symbolized reports at
  # a fraction of -O3 -g's compile time.
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -DNDEBUG")
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

# The core library: one concept per file under src/, the CLI front end excluded.
file(GLOB_RECURSE SIDESLIP_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER SIDESLIP_CORE_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(sideslip_core STATIC ${SIDESLIP_CORE_SOURCES})
target_include_directories(sideslip_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(sideslip_core PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)

# The version and git commit (src/core/version.cpp), regenerated on every build: the commit can change
# without a reconfigure.
set(SIDESLIP_VERSION_HEADER ${PROJECT_BINARY_DIR}/generated/sideslip/version_info.hpp)
add_custom_target(sideslip_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DTEMPLATE=${PROJECT_SOURCE_DIR}/cmake/version_info.hpp.in -DOUTPUT=${SIDESLIP_VERSION_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_version_header.cmake
  BYPRODUCTS ${SIDESLIP_VERSION_HEADER}
  COMMENT "Version header (git commit)" VERBATIM)
add_dependencies(sideslip_core sideslip_version_header)
target_include_directories(sideslip_core PRIVATE ${PROJECT_BINARY_DIR}/generated)

# Where `cmake --install` puts the shipped data; the tool looks there after the current directory
# (formats/data_files.hpp). Only that source sees the path, so a new prefix rebuilds one file.
include(GNUInstallDirs)
set(SIDESLIP_DATA_SUBDIR ${CMAKE_INSTALL_DATADIR}/sideslip)
# The binary in this build tree (not an installed copy) also reads the source tree's data.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/formats/data_files.cpp PROPERTIES
  COMPILE_DEFINITIONS "SIDESLIP_INSTALLED_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/sideslip\";SIDESLIP_BUILD_TREE_DIR=\"${PROJECT_BINARY_DIR}\";SIDESLIP_SOURCE_TREE_DIR=\"${PROJECT_SOURCE_DIR}\"")

file(GLOB SIDESLIP_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(sideslip ${SIDESLIP_CLI_SOURCES})
# Unity build (SIDESLIP_UNITY): the CLI's files share CLI11, fmt and JSON, whose templates then compile
# once (16 files: 20 s of compiler time against 115 s at -O3); a name in one file's anonymous namespace
# must differ from every other file's of src/cli/.
set_target_properties(sideslip PROPERTIES UNITY_BUILD ${SIDESLIP_UNITY} UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(sideslip PRIVATE sideslip_core CLI11::CLI11)

# Install (README.md#install): the binary, sideslip-plot (scripts/plot) and the man page; configs, shipped
# maneuvers, measured laps (with their licence notice), examples, the README's example input and the
# plot script under share/sideslip; the bash completion where bash-completion looks; the documents and
# the Debian copyright file under share/doc/sideslip.
install(TARGETS sideslip RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY configs data examples DESTINATION ${SIDESLIP_DATA_SUBDIR})
# The README's first example input, under the same relative name, so its commands work installed.
install(FILES tests/data/bicycle_sine_0p025.csv DESTINATION ${SIDESLIP_DATA_SUBDIR}/tests/data)
install(PROGRAMS scripts/plot DESTINATION ${SIDESLIP_DATA_SUBDIR}/scripts)
install(PROGRAMS scripts/plot DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME sideslip-plot)
# sideslip(1), written from the built binary's help (cmake/write_man_page.cmake).
set(SIDESLIP_MAN_PAGE ${PROJECT_BINARY_DIR}/man/sideslip.1)
add_custom_command(OUTPUT ${SIDESLIP_MAN_PAGE}
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:sideslip> -DVERSION=${PROJECT_VERSION} -DOUTPUT=${SIDESLIP_MAN_PAGE}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_man_page.cmake
  DEPENDS sideslip ${PROJECT_SOURCE_DIR}/cmake/write_man_page.cmake
  COMMENT "Man page sideslip.1 from the help" VERBATIM)
add_custom_target(sideslip_man_page ALL DEPENDS ${SIDESLIP_MAN_PAGE})
install(FILES ${SIDESLIP_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES packaging/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES scripts/sideslip-completion.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME sideslip)
install(FILES README.md CHANGELOG.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

# `cpack -G DEB` in the build directory: a Debian package of the same install, depending on the
# Debian packages the binary links (found by dpkg-shlibdeps) and suggesting the plot script's.
set(CPACK_PACKAGE_NAME sideslip)
set(CPACK_PACKAGE_VENDOR "sideslip developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Evaluate vehicle sideslip-angle estimators on recorded maneuvers")
set(CPACK_PACKAGE_CONTACT "sideslip developers")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # dpkg-shlibdeps (dpkg-dev) finds the libraries it links
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3-matplotlib, python3-numpy")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # the packaged binary without its symbol table (`cmake --install --strip` alike)
include(CPack)

if(SIDESLIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SIDESLIP_BUILD_BENCH AND NOT SIDESLIP_FUZZ)  # timings of sanitized code would mean nothing
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(tests/bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()
if(SIDESLIP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
