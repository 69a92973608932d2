find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per folder under tests/ (bench and golden excepted), so that areas build apart.
file(GLOB SIDESLIP_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SIDESLIP_TEST_DIRS})
  get_filename_component(area ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR area STREQUAL "bench" OR area STREQUAL "golden" OR area STREQUAL "data"
     OR area STREQUAL "fuzz")
    continue()
  endif()
  file(GLOB_RECURSE area_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT area_sources)
    continue()
  endif()
  add_executable(${area}_tests ${area_sources})
  target_link_libraries(${area}_tests PRIVATE sideslip_core GTest::gtest GTest::gtest_main)
  target_include_directories(${area}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # End-to-end tests run the real executable on the shipped files.
  target_compile_definitions(${area}_tests PRIVATE
    SIDESLIP_EXE="$<TARGET_FILE:sideslip>"
    SIDESLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(area STREQUAL "install")  # installs this build tree into a temporary prefix and packages it
    target_compile_definitions(${area}_tests PRIVATE SIDESLIP_BUILD_DIR="${PROJECT_BINARY_DIR}"
      SIDESLIP_CMAKE_COMMAND="${CMAKE_COMMAND}" SIDESLIP_CPACK_COMMAND="${CMAKE_CPACK_COMMAND}")
    add_dependencies(${area}_tests sideslip_man_page)  # installed with the binary
  endif()
  add_dependencies(${area}_tests sideslip)
  gtest_discover_tests(${area}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
