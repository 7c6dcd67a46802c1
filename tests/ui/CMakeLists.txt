# Qt Test programs of the window: one program per tests/ui/*Test.cpp, each one ctest
# entry, run with QT_QPA_PLATFORM=offscreen (no display, no OpenGL). Programs named
# *GlTest.cpp draw with OpenGL and run under xvfb-run (Mesa llvmpipe), skipped where it
# is absent. check-headless.sh runs the built `houghfusion` without a display.
# tests/ui/annotation has its own list.
if(NOT TARGET hf_ui)
  return()
endif()

find_program(HF_XVFB_RUN xvfb-run)
file(GLOB _ui_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
foreach(source ${_ui_tests})
  get_filename_component(name ${source} NAME_WE)
  set(target hf_test_ui_${name})
  add_executable(${target} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/common/UiTestSupport.h)
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  hf_target_defaults(${target})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  target_link_libraries(${target} PRIVATE hf_ui Qt6::Test)
  target_compile_definitions(${target} PRIVATE HF_SHARED_DATA="${HF_SHARED_DATA}"
                                               HF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp/${name}")
  if(name MATCHES "GlTest$")
    if(HF_XVFB_RUN)
      add_test(NAME ui.${name} COMMAND ${HF_XVFB_RUN} -a $<TARGET_FILE:${target}>)
      set_tests_properties(ui.${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
    else()
      add_test(NAME ui.${name} COMMAND sh -c "echo 'SKIP: xvfb-run is absent (apt install xvfb xauth)'; exit 77")
    endif()
  else()
    add_test(NAME ui.${name} COMMAND ${target})
    set_tests_properties(ui.${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  set_tests_properties(ui.${name} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  # These measure how fast the UI thread answers a timer while the engine works: alone,
  # so that other tests do not share the cores they measure.
  if(name MATCHES "^(TrainRunTest|EvaluatePageTest)$")
    set_tests_properties(ui.${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endforeach()

if(TARGET houghfusion)
  add_test(NAME ui.headless COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check-headless.sh $<TARGET_FILE:houghfusion>
                                       ${CMAKE_CURRENT_BINARY_DIR}/tmp/headless)
  set_tests_properties(ui.headless PROPERTIES TIMEOUT 600)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/annotation/CMakeLists.txt)
  add_subdirectory(annotation)
endif()
