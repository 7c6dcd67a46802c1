# hf_engine: the Qt-free library. Sources are found per module so that adding a file
# to a module needs no edit here; CUDA translation units (*.cu) join only CUDA builds.
set(HF_ENGINE_MODULES core io synth fusion forest detect eval annotate session)

configure_file(include/hf/Config.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/hf/Config.h @ONLY)

set(_sources)
foreach(module ${HF_ENGINE_MODULES})
  file(GLOB _cpp CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/*.cpp)
  list(APPEND _sources ${_cpp})
  if(HF_HAVE_CUDA)
    file(GLOB _cu CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/*.cu)
    list(APPEND _sources ${_cu})
  endif()
endforeach()

if(HF_HAVE_CUDA)
  # Object masks must equal the CPU's bit for bit (ids, counts, visible fractions): no
  # fused multiply-adds in that kernel, as the host's x86-64 baseline has none either
  # (a contracted box-face test flipped a few pixels on an H100).
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/annotate/MaskCUDA.cu PROPERTIES COMPILE_OPTIONS "--fmad=false")
endif()

add_library(hf_engine STATIC ${_sources})
add_library(hf::engine ALIAS hf_engine)
hf_target_defaults(hf_engine)
target_include_directories(hf_engine
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(hf_engine SYSTEM PUBLIC ${HF_RAPIDJSON_INCLUDE_DIR})
target_link_libraries(hf_engine
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX Threads::Threads
  PRIVATE PNG::PNG ZLIB::ZLIB)
if(HF_HAVE_JPEG)
  target_link_libraries(hf_engine PRIVATE JPEG::JPEG)
endif()
if(HF_HAVE_OPENNI2)
  target_include_directories(hf_engine SYSTEM PRIVATE ${HF_OPENNI2_INCLUDE_DIR})
  target_link_libraries(hf_engine PRIVATE ${HF_OPENNI2_LIBRARY})
endif()
if(HF_HAVE_ASSIMP)
  target_link_libraries(hf_engine PRIVATE assimp::assimp)
endif()
if(HF_HAVE_CUDA)
  # Each host thread gets its own default stream: the engine sessions are thread-confined,
  # so a session's kernels, copies and synchronisations stay on its thread's stream and
  # two sessions on two threads overlap on one GPU (the legacy default stream would
  # serialise them). Public, so tests and benchmarks that launch kernels agree.
  target_compile_definitions(hf_engine PUBLIC CUDA_API_PER_THREAD_DEFAULT_STREAM=1)
  target_compile_options(hf_engine PUBLIC $<$<COMPILE_LANGUAGE:CUDA>:--default-stream=per-thread>)
  target_link_libraries(hf_engine PUBLIC CUDA::cudart_static)
  set_target_properties(hf_engine PROPERTIES CUDA_SEPARABLE_COMPILATION OFF)
endif()
