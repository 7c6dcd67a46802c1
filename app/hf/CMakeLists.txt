# The `hf` command line: no Qt, so it builds wherever the engine builds. Everything but
# main.cpp goes into hf_cli, a static library, so tests can drive the parser, the verb
# table and whole verbs in-process.
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/verbs/*.cpp)
list(REMOVE_ITEM _sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(_sources AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_library(hf_cli STATIC ${_sources})
  hf_target_defaults(hf_cli)
  target_include_directories(hf_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(hf_cli PUBLIC hf::engine)

  add_executable(hf main.cpp)
  hf_target_defaults(hf)
  target_link_libraries(hf PRIVATE hf_cli)
  install(TARGETS hf RUNTIME DESTINATION bin)
endif()
