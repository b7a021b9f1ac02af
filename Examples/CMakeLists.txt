# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# The command-line tool and other examples built on the ToonVTK modules.
add_subdirectory(toon-render)
