add_subdirectory(wcmps)
