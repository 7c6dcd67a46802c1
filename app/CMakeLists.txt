add_subdirectory(hf)
if(HF_HAVE_QT AND EXISTS ${CMAKE_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(houghfusion)
endif()
