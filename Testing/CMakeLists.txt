# Project-wide tests: the installed package, the command-line tool.
add_subdirectory(Install)
