# The `hf` command line: no Qt, so it builds wherever the engine builds.
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/verbs/*.cpp)
if(_sources)
  add_executable(hf ${_sources})
  hf_target_defaults(hf)
  target_include_directories(hf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(hf PRIVATE hf::engine)
  install(TARGETS hf RUNTIME DESTINATION bin)
endif()
