add_subdirectory(seastrip)
