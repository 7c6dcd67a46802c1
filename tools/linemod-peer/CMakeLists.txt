# hf-linemod-peer: OpenCV's LINEMOD as the peer detector of issue 6 (README.md).
# Built only with -DHF_BUILD_PEERS=ON; needs OpenCV 4 with the contrib rgbd module
# (cv::linemod), on Debian 12: apt-get install libopencv-contrib-dev.
if(NOT TARGET hf_cli)
  message(FATAL_ERROR "HF_BUILD_PEERS: tools/linemod-peer uses hf_cli's argument parser; build the app too")
endif()

# libopencv-contrib-dev alone ships no OpenCVConfig.cmake (libopencv-dev does), so the
# headers and the three libraries are looked for directly when the config is absent.
find_package(OpenCV 4 QUIET COMPONENTS core imgproc rgbd)
add_library(hf_peer_opencv INTERFACE)
if(OpenCV_FOUND)
  target_include_directories(hf_peer_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(hf_peer_opencv INTERFACE ${OpenCV_LIBS})
else()
  find_path(HF_OPENCV_INCLUDE_DIR opencv2/rgbd/linemod.hpp PATH_SUFFIXES opencv4)
  find_library(HF_OPENCV_RGBD_LIBRARY opencv_rgbd)
  find_library(HF_OPENCV_IMGPROC_LIBRARY opencv_imgproc)
  find_library(HF_OPENCV_CORE_LIBRARY opencv_core)
  if(NOT HF_OPENCV_INCLUDE_DIR OR NOT HF_OPENCV_RGBD_LIBRARY OR NOT HF_OPENCV_IMGPROC_LIBRARY
     OR NOT HF_OPENCV_CORE_LIBRARY)
    message(FATAL_ERROR "HF_BUILD_PEERS=ON needs OpenCV 4 with the rgbd module (opencv2/rgbd/linemod.hpp, "
                        "libopencv_rgbd): apt-get install libopencv-contrib-dev, or configure with -DHF_BUILD_PEERS=OFF")
  endif()
  target_include_directories(hf_peer_opencv SYSTEM INTERFACE ${HF_OPENCV_INCLUDE_DIR})
  target_link_libraries(hf_peer_opencv INTERFACE ${HF_OPENCV_RGBD_LIBRARY} ${HF_OPENCV_IMGPROC_LIBRARY}
                                                 ${HF_OPENCV_CORE_LIBRARY})
endif()

add_library(hf_linemod_peer STATIC LinemodModel.cpp OpenCvFrames.cpp PeerEvaluation.cpp PeerReport.cpp)
hf_target_defaults(hf_linemod_peer)
target_include_directories(hf_linemod_peer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hf_linemod_peer PUBLIC hf::engine hf_peer_opencv)

add_executable(hf-linemod-peer main.cpp)
hf_target_defaults(hf-linemod-peer)
target_link_libraries(hf-linemod-peer PRIVATE hf_linemod_peer hf_cli)

if(HF_BUILD_TESTS)
  add_executable(hf_test_linemod_peer tests/LinemodPeerTest.cpp)
  hf_target_defaults(hf_test_linemod_peer)
  target_include_directories(hf_test_linemod_peer PRIVATE ${CMAKE_SOURCE_DIR}/tests/engine/common)
  target_link_libraries(hf_test_linemod_peer PRIVATE hf_linemod_peer GTest::gtest_main)
  target_compile_definitions(hf_test_linemod_peer PRIVATE HF_SHARED_DATA="${HF_SHARED_DATA}"
                                                          HF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  gtest_discover_tests(hf_test_linemod_peer DISCOVERY_TIMEOUT 60
                       PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

  # The binary: help, and one-line reasons for bad input (check-hf.sh of tests/app).
  set(_check ${CMAKE_SOURCE_DIR}/tests/app/check-hf.sh)
  set(_peer $<TARGET_FILE:hf-linemod-peer>)
  add_test(NAME linemod_peer.help COMMAND sh ${_check} --expect "^Usage: hf-linemod-peer" --expect "--depth-range MM"
                                          -- ${_peer} --help)
  add_test(NAME linemod_peer.missing_option COMMAND sh ${_check} --exit 2 --one-line-stderr --expect "--test"
                                                    -- ${_peer} --train /nonexistent/train --out /nonexistent/out)
  add_test(NAME linemod_peer.bad_folder COMMAND sh ${_check} --exit 1 --one-line-stderr
                                                --expect "/nonexistent/train.* not a dataset folder"
                                                -- ${_peer} --train /nonexistent/train --test /nonexistent/test
                                                --out /nonexistent/out)
endif()
