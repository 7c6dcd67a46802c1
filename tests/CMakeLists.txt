if(HF_BUILD_TESTS)
  include(GoogleTest)
endif()

# One GoogleTest binary per engine module (tests/engine/<module>/*.cpp); each test is
# its own ctest entry. HF_SHARED_DATA points at ../shared/data for tests that read
# real data and skip when it is absent.
set(HF_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "The shared real-data folder")
if(HF_BUILD_TESTS)
  file(GLOB _modules LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/engine
       ${CMAKE_CURRENT_SOURCE_DIR}/engine/*)
  foreach(module ${_modules})
    if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/engine/${module} OR module STREQUAL "common")
      continue()
    endif()
    file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/${module}/*.cpp)
    if(HF_HAVE_CUDA)
      file(GLOB _cu CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/${module}/*.cu)
      list(APPEND _sources ${_cu})
    endif()
    if(NOT _sources)
      continue()
    endif()
    set(target hf_test_${module})
    add_executable(${target} ${_sources})
    hf_target_defaults(${target})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/engine/common
                                                 ${CMAKE_SOURCE_DIR}/engine/src)
    target_link_libraries(${target} PRIVATE hf::engine GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE HF_SHARED_DATA="${HF_SHARED_DATA}"
                                                 HF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  endforeach()
endif()

if(HF_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(HF_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(HF_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
# The window's Qt Test programs (tests/ui), where Qt and hf_ui are built.
if(HF_BUILD_TESTS AND TARGET hf_ui AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
