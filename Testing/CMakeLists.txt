# Project-wide tests: the installed package, the command-line tool.
add_subdirectory(Install)
if (TARGET toon-render)
  add_subdirectory(toon-render)
endif ()
