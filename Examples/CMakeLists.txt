# add_subdirectory(toon-render)
