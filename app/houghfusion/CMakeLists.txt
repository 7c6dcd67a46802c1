# houghfusion: the window (everything but main.cpp is the hf_ui library in ui/).
add_executable(houghfusion main.cpp)
hf_target_defaults(houghfusion)
target_link_libraries(houghfusion PRIVATE hf_ui)
install(TARGETS houghfusion RUNTIME DESTINATION bin)
