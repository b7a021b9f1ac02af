# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# A project outside ToonVTK that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.12...3.25)
project(ToonVTKConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(ToonVTK REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources RenderingCore RenderingOpenGL2)

add_executable(toon-consumer toon-consumer.cxx)
target_link_libraries(toon-consumer PRIVATE ToonVTK::RenderingToon VTK::FiltersSources)
vtk_module_autoinit(TARGETS toon-consumer MODULES ToonVTK::RenderingToon VTK::RenderingOpenGL2)
