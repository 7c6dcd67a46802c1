# Every dependency comes from a distribution package; nothing is downloaded.
# scripts/install-deps installs the Debian packages named in the messages below.

# hf_resolve(<option> <found> <what>) sets HF_HAVE_<X> from a tri-state option.
macro(hf_resolve option found what)
  string(REPLACE "HF_WITH_" "HF_HAVE_" _have ${option})
  string(TOUPPER "${${option}}" _value)
  if(_value STREQUAL "OFF")
    set(${_have} OFF)
  elseif(${found})
    set(${_have} ON)
  elseif(_value STREQUAL "ON")
    message(FATAL_ERROR "${option}=ON but ${what} was not found. "
                        "Install it (scripts/install-deps) or configure with ${option}=AUTO or OFF.")
  else()
    set(${_have} OFF)
  endif()
endmacro()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# rapidjson is header-only; machines without the Debian package carry its headers in
# .deps/rapidjson/include (see scripts/gpu-check).
find_path(HF_RAPIDJSON_INCLUDE_DIR rapidjson/document.h
          HINTS ${HF_RAPIDJSON_DIR} ${CMAKE_SOURCE_DIR}/.deps/rapidjson/include)
if(NOT HF_RAPIDJSON_INCLUDE_DIR)
  message(FATAL_ERROR "rapidjson headers not found: install rapidjson-dev or set HF_RAPIDJSON_DIR")
endif()

# JPEG (7-Scenes colour frames).
set(_jpeg_found OFF)
if(NOT HF_WITH_JPEG STREQUAL "OFF")
  find_package(JPEG QUIET)
  set(_jpeg_found ${JPEG_FOUND})
endif()
hf_resolve(HF_WITH_JPEG _jpeg_found "libjpeg (Debian libjpeg62-turbo-dev)")

# OpenNI2 (live devices and .oni playback).
set(_openni_found OFF)
if(NOT HF_WITH_OPENNI2 STREQUAL "OFF")
  find_path(HF_OPENNI2_INCLUDE_DIR OpenNI.h PATH_SUFFIXES openni2)
  find_library(HF_OPENNI2_LIBRARY OpenNI2)
  if(HF_OPENNI2_INCLUDE_DIR AND HF_OPENNI2_LIBRARY)
    set(_openni_found ON)
  endif()
endif()
hf_resolve(HF_WITH_OPENNI2 _openni_found "OpenNI2 (Debian libopenni2-dev)")

# Assimp (mesh files for the synthetic generator: OBJ+MTL, glTF/GLB, DAE). Declared here,
# not beside the other options, because only the synth module needs it.
set(HF_WITH_ASSIMP AUTO CACHE STRING "Load mesh files in hf synth with Assimp (AUTO, ON, OFF)")
set_property(CACHE HF_WITH_ASSIMP PROPERTY STRINGS AUTO ON OFF)
set(_assimp_found OFF)
if(NOT HF_WITH_ASSIMP STREQUAL "OFF")
  find_package(assimp QUIET CONFIG)
  if(TARGET assimp::assimp)
    set(_assimp_found ON)
  endif()
endif()
hf_resolve(HF_WITH_ASSIMP _assimp_found "Assimp (Debian libassimp-dev)")

# CUDA: AUTO builds the backend when nvcc works.
set(_cuda_found OFF)
if(NOT HF_WITH_CUDA STREQUAL "OFF")
  if(NOT CMAKE_CUDA_COMPILER AND NOT DEFINED ENV{CUDACXX} AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    set(_cuda_found ON)
  endif()
endif()
hf_resolve(HF_WITH_CUDA _cuda_found "a working CUDA compiler (nvcc)")
if(HF_HAVE_CUDA)
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 90)
  endif()
  # A static runtime lets a binary built on one machine run on another with only a driver.
  set(CMAKE_CUDA_RUNTIME_LIBRARY Static)
  enable_language(CUDA)
  # CMake 3.25 (Debian 12) does not know nvcc's C++20 flag; nvcc >= 12 has it.
  if(NOT CMAKE_CUDA20_STANDARD_COMPILE_OPTION AND CMAKE_CUDA_COMPILER_VERSION VERSION_GREATER_EQUAL 12.0)
    set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
    set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
  endif()
  set(CMAKE_CUDA_STANDARD 20)
  set(CMAKE_CUDA_STANDARD_REQUIRED ON)
  find_package(CUDAToolkit REQUIRED)
endif()

# Qt 6 for the window (ui/, app/houghfusion, tests/ui): Widgets, OpenGLWidgets and Test
# are needed (Debian qt6-base-dev, libqt6opengl6-dev); Charts and Svg are used where found
# (qt6-charts-dev, qt6-svg-dev) and HF_HAVE_QT_CHARTS says whether Charts was.
set(_qt_found OFF)
if(NOT HF_WITH_QT STREQUAL "OFF")
  find_package(Qt6 6.2 QUIET COMPONENTS Widgets OpenGLWidgets Test OPTIONAL_COMPONENTS Charts Svg)
  set(_qt_found ${Qt6_FOUND})
endif()
hf_resolve(HF_WITH_QT _qt_found "Qt 6 Widgets/OpenGLWidgets/Test (Debian qt6-base-dev libqt6opengl6-dev)")
set(HF_HAVE_QT_CHARTS OFF)
if(HF_HAVE_QT AND TARGET Qt6::Charts)
  set(HF_HAVE_QT_CHARTS ON)
endif()

if(HF_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(HF_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
