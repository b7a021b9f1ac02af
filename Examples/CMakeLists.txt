# The command-line tool and other examples built on the ToonVTK modules.
add_subdirectory(toon-render)
