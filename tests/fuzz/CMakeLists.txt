# libFuzzer targets (the `fuzz` preset, clang): one executable per *Fuzz.cpp, linked
# with -fsanitize=fuzzer,address,undefined. The engine itself is compiled with
# coverage and sanitizer instrumentation (cmake/HfWarnings.cmake), so the fuzzer
# sees and checks the parsers' code, not only the entry points.
# Run: build/fuzz/tests/fuzz/<Name>Fuzz -max_total_time=60 [corpus folder]
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HF_BUILD_FUZZERS needs clang (libFuzzer); configure with the `fuzz` preset")
endif()

file(GLOB _fuzzers CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*Fuzz.cpp)
foreach(source ${_fuzzers})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  hf_target_defaults(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/engine/src)
  target_link_libraries(${name} PRIVATE hf::engine)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/fuzz)
endforeach()
