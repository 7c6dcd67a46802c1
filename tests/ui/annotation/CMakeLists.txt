# Qt Test suites of the annotation editing classes (ui/annotation): one binary per
# *Test.cpp, run under the offscreen platform (they need no OpenGL). Names start with
# hf_test_ui_ like the window's own tests (tests/ui), which adds this folder.
file(GLOB _annotation_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
foreach(source ${_annotation_tests})
  get_filename_component(name ${source} NAME_WE)
  set(target hf_test_ui_${name})
  add_executable(${target} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/AnnotationTestSupport.h)
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  if(COMMAND hf_target_defaults)
    hf_target_defaults(${target})
  endif()
  target_link_libraries(${target} PRIVATE hf_ui Qt6::Test Qt6::Widgets)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE HF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_test(NAME ui.annotation.${name} COMMAND ${target})
  set_tests_properties(ui.annotation.${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endforeach()
