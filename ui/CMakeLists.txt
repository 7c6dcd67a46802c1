# hf_ui: the window's library (namespace hf::ui) over hf::engine: the engine worker and
# its controller (engine/), the views (views/), the themed actions (actions/), the window,
# its settings and the headless runner (app/), and the annotation editing (annotation/).
# Sources are globbed, so adding a file needs no edit here. Includes are written from the
# repository root ("ui/views/ModelView.h"); files of one folder may include each other by
# name.
file(GLOB_RECURSE _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(hf_ui STATIC ${_sources} ${CMAKE_SOURCE_DIR}/resources/houghfusion.qrc)
set_target_properties(hf_ui PROPERTIES AUTOMOC ON AUTORCC ON)
hf_target_defaults(hf_ui)
target_include_directories(hf_ui PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hf_ui PUBLIC hf::engine Qt6::Widgets Qt6::OpenGLWidgets)
if(HF_HAVE_QT_CHARTS)
  target_link_libraries(hf_ui PUBLIC Qt6::Charts)
  target_compile_definitions(hf_ui PUBLIC HF_UI_HAVE_CHARTS=1)
endif()
