#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Runs a command where it can open an X display: as it is when DISPLAY is set,
# under Xvfb otherwise (ParaView's Debian build renders through GLX).
if [ -n "${DISPLAY:-}" ]; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$@"
