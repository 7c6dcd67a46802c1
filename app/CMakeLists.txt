add_subdirectory(hf)
