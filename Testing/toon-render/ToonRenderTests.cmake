# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# The toon-render tests; toon_render_test() is in CMakeLists.txt. Pictures are small
# (320x240 unless a test needs more) to keep the baselines small.

#------------------------------------------------------------------------------
# Every input format: the file is read, its surface drawn cel shaded with an outline, and
# the picture matches the baseline. Each also checks what was read and that the bands can be
# counted in the picture.
set(small --size 320x240 --report json)
set(one_actor
  "actors.# == 1" "one actor"
  "actors.0.triangles > 0" "the surface has triangles"
  "actors.0.outlinePixels > 100" "the silhouette outline is drawn"
  "image.coverage > 0.1" "the model covers a good part of the picture")

toon_render_test(vtp RENDER BASELINE
  ARGS @DATA@/sphere.vtp -o @OUT@ ${small}
  CHECKS ${one_actor}
    "actors.0.dataType == 'vtkPolyData'" "the .vtp file holds poly data"
    "actors.0.file == '@DATA@/sphere.vtp'" "the report names the file"
    "actors.0.bands == 8" "the sphere, 1.2 scene sizes away, gets K / d = 10.5 / 1.2, clamped to 8 bands"
    "actors.0.levels >= actors.0.bands" "each of the 8 bands shows as its own shade")
toon_render_test(vtu RENDER BASELINE
  ARGS @DATA@/ball.vtu -o @OUT@ ${small}
  CHECKS ${one_actor}
    "actors.0.dataType == 'vtkUnstructuredGrid'" "the .vtu file holds an unstructured grid"
    "actors.0.points == 339" "all 339 points of the tetrahedra are read"
    "actors.0.levels >= actors.0.bands" "the outer surface of the tetrahedra shows every band")
toon_render_test(vts RENDER BASELINE
  ARGS @DATA@/shell.vts -o @OUT@ ${small} --azimuth 25 --elevation 35
  CHECKS ${one_actor}
    "actors.0.dataType == 'vtkStructuredGrid'" "the .vts file holds a structured grid"
    "actors.0.points == 891" "all 33 x 9 x 3 points are read"
    "actors.0.levels >= 4" "the curved shell shows at least 4 shades")
toon_render_test(vtr RENDER BASELINE
  ARGS @DATA@/slab.vtr -o @OUT@ ${small} --azimuth 35 --elevation 30 --color-by Wave --colormap coolwarm
  CHECKS ${one_actor}
    "actors.0.dataType == 'vtkRectilinearGrid'" "the .vtr file holds a rectilinear grid"
    "actors.0.colorArray == 'point:Wave'" "it is coloured by the point array Wave"
    "actors.0.levels > 8" "the colour map adds shades to the flat faces")
toon_render_test(vti RENDER BASELINE
  ARGS @DATA@/block.vti -o @OUT@ ${small} --azimuth -35 --elevation 30 --color-by Density --colormap rainbow
  CHECKS ${one_actor}
    "actors.0.dataType == 'vtkImageData'" "the .vti file holds image data"
    "actors.0.colorArray == 'point:Density'" "it is coloured by the point array Density"
    "actors.0.levels > 8" "the colour map adds shades to the flat faces")
toon_render_test(vtm RENDER BASELINE
  ARGS @DATA@/parts.vtm -o @OUT@ ${small} --color-by cell:BlockId --colormap rainbow --elevation 25
  CHECKS ${one_actor}
    "actors.0.dataType == 'vtkMultiBlockDataSet'" "the .vtm file holds a multiblock data set"
    "actors.0.points == 1009" "the points of all three blocks are read"
    "actors.0.colorArray == 'cell:BlockId'" "the blocks are coloured by the BlockId the surface filter adds"
    "actors.0.levels >= 9" "three colours in several bands each")
toon_render_test(vtk-polydata RENDER BASELINE
  ARGS @DATA@/torus.vtk -o @OUT@ ${small} --elevation 35
  CHECKS ${one_actor}
    "actors.0.dataType == 'vtkPolyData'" "the legacy ASCII file holds poly data"
    "actors.0.levels >= actors.0.bands" "the torus shows every band")
toon_render_test(vtk-grid RENDER BASELINE
  ARGS @DATA@/ball.vtk -o @OUT@ ${small}
  CHECKS ${one_actor}
    "actors.0.dataType == 'vtkUnstructuredGrid'" "the legacy binary file holds an unstructured grid"
    "actors.0.levels >= actors.0.bands" "the ball shows every band")
# A finite-element export (legacy ASCII): tetrahedra with their boundary triangles, an
# interface between two materials stored as triangles, lines and vertices. It must look like
# the tetrahedra alone (fem-volume.vtk): the same triangles, the same outline pixel count
# (the two tests check the same number), and the baseline is the same picture.
set(fem_view --azimuth 30 --elevation 25)
toon_render_test(vtk-fem RENDER BASELINE
  ARGS @DATA@/fem.vtk -o @OUT@ ${small} ${fem_view}
  CHECKS ${one_actor}
    "actors.0.dataType == 'vtkUnstructuredGrid'" "the legacy ASCII file holds an unstructured grid"
    "actors.0.triangles == 132" "each of the 66 boundary squares is drawn once, as 2 triangles: no copy, no interface"
    "actors.0.outlinePixels == 2842" "as many outline pixels as the tetrahedra alone: no line along a boundary triangle's edge"
    "actors.0.levels >= 3" "three faces in three shades")
toon_render_test(vtk-fem-volume RENDER
  ARGS @DATA@/fem-volume.vtk -o @OUT@ ${small} ${fem_view}
  CHECKS ${one_actor}
    "actors.0.triangles == 132" "the tetrahedra's outer surface: 66 squares"
    "actors.0.outlinePixels == 2842" "the outline pixel count vtk-fem must match")
toon_render_test(stl RENDER BASELINE
  ARGS @DATA@/teapot.stl -o @OUT@ ${small}
  CHECKS ${one_actor}
    "actors.0.triangles == 4032" "all 4032 triangles of the binary STL teapot are drawn"
    "actors.0.levels >= actors.0.bands" "the teapot shows every band (its normals are computed: STL has none)")
toon_render_test(ply RENDER BASELINE
  ARGS @DATA@/cylinder.ply -o @OUT@ ${small} --color-by RGB --elevation 30
  CHECKS ${one_actor}
    "actors.0.colorArray == 'point:RGB'" "the PLY vertex colours are used as they are"
    "actors.0.levels >= 6" "two colours, each in bands")
toon_render_test(obj RENDER BASELINE
  ARGS @DATA@/sphere.obj -o @OUT@ ${small}
  CHECKS ${one_actor}
    "actors.0.triangles == 1152" "all 1152 triangles of the OBJ sphere are drawn"
    "actors.0.levels >= actors.0.bands" "the sphere shows every band")
toon_render_test(off RENDER BASELINE
  ARGS @DATA@/icosahedron.off -o @OUT@ ${small} --azimuth 20
  CHECKS ${one_actor}
    "actors.0.triangles == 20" "the 20 faces of the OFF icosahedron are drawn"
    "actors.0.levels >= 4" "its flat faces (normals split at the 30 degree feature angle) show several shades")

#------------------------------------------------------------------------------
# The built-in scene and the options.
set(near_far
  "actors.# == 2" "two teapots"
  "actors.0.distance < actors.1.distance" "the first is the near one")

toon_render_test(builtin RENDER BASELINE SAVE
  ARGS -o @OUT@ --size 480x300 --report json
  CHECKS ${near_far}
    "actors.0.file == null" "the built-in scene reads no file"
    "actors.0.bands == 8" "the near teapot gets 8 bands"
    "actors.1.bands == 2" "the far teapot gets 2 bands"
    "actors.0.levels >= 8" "8 shades can be counted on the near teapot"
    "actors.1.levels >= 2" "2 shades can be counted on the far teapot"
    "actors.0.levels > actors.1.levels" "the near teapot shows more shades than the far one"
    "actors.0.lineWidth > actors.1.lineWidth*2" "the near outline is more than twice as wide as the far one"
    "actors.1.outlinePixels > 50" "the far teapot has its outline too")
toon_render_test(several-inputs RENDER BASELINE
  ARGS @DATA@/teapot.stl @DATA@/sphere.obj @DATA@/torus.vtk -o @OUT@ --size 480x240 --report json
    --depth-step 1.5 --elevation 25
  CHECKS
    "actors.# == 3" "one actor per input"
    "actors.0.distance < actors.1.distance" "the second input is further away than the first"
    "actors.1.distance < actors.2.distance" "the third input is further away than the second"
    "actors.0.bands > actors.1.bands" "the first has more bands than the second"
    "actors.1.bands > actors.2.bands" "the second has more bands than the third"
    "actors.0.lineWidth > actors.2.lineWidth" "the first has a wider outline than the third"
    "actors.0.screenBox.0 < actors.1.screenBox.0" "the second lies to the right of the first"
    "actors.1.screenBox.0 < actors.2.screenBox.0" "the third lies to the right of the second"
    "actors.0.scale == 1" "the largest input keeps its size"
    "actors.1.scale > 4" "the small sphere is scaled up to the teapot's size"
    "actors.1.levels >= 2" "the second shows its bands"
    "actors.2.outlinePixels > 20" "the third has its outline")
toon_render_test(keep-sizes RENDER
  ARGS @DATA@/teapot.stl @DATA@/sphere.obj -o @OUT@ --size 480x240 --report json --keep-sizes
  CHECKS
    "actors.1.scale == 1" "--keep-sizes leaves the small sphere small"
    "actors.1.distance > actors.0.distance" "and still further away")
toon_render_test(fixed-bands RENDER BASELINE
  ARGS -o @OUT@ --size 480x300 --report json --bands 3
  CHECKS ${near_far}
    "actors.0.bands == 3" "--bands 3 gives the near teapot 3 bands"
    "actors.1.bands == 3" "--bands 3 gives the far teapot 3 bands"
    "actors.0.levels >= 3" "3 shades on the near teapot"
    "actors.0.levels <= 4" "and no more, but for the highlight"
    "bandMapping.min == 3" "the mapping's range is 3 to 3"
    "bandMapping.max == 3" "the mapping's range is 3 to 3")
toon_render_test(plain RENDER BASELINE
  ARGS -o @OUT@ --size 480x300 --report json --plain
  CHECKS ${near_far}
    "shading == 'plain'" "the report says plain shading"
    "actors.0.bands == null" "no band count"
    "actors.0.lineWidth == null" "no outline"
    "actors.0.outlinePixels == 0" "no outline pixels"
    "actors.0.levels > 20" "smooth shading has many more shades than 8 bands")
toon_render_test(outline-hull RENDER BASELINE
  ARGS -o @OUT@ --size 480x300 --report json --outline hull
  CHECKS ${near_far}
    "outline == 'hull'" "the report says hull"
    "actors.0.outlinePixels > 300" "the near hull outline is drawn"
    "actors.1.outlinePixels > 50" "the far hull outline is drawn"
    "actors.0.lineWidth > actors.1.lineWidth" "the near outline is wider")
# The screen kind: one pass over the picture. toon-render renders once, so this is the
# window's first frame. The widths are measured in the picture (outlineWidth).
toon_render_test(outline-screen RENDER BASELINE
  ARGS -o @OUT@ --size 480x300 --report json --outline screen
  CHECKS ${near_far}
    "outline == 'screen'" "the report says screen"
    "actors.0.outlinePixels > 300" "the near teapot's screen outline is drawn"
    "actors.1.outlinePixels > 50" "the far teapot's screen outline is drawn"
    "image.coverage > 0.1" "the teapots cover over a tenth of the picture, as without lines (a picture inked all over gives 0: its corner is outline)"
    "actors.0.levels >= 8" "the near teapot's 8 bands still show between its lines"
    "actors.0.lineWidth > actors.1.lineWidth*2" "the mapping's width at the near teapot is more than twice that at the far one"
    "actors.0.outlineWidth >= actors.1.outlineWidth+2" "the near lines, measured, are at least 2 px wider than the far ones"
    "actors.1.outlineWidth >= 1" "the far lines are measured too")
toon_render_test(outline-unknown ERROR "--outline 'ink': must be one of none, silhouette, hull, screen"
  EXIT 2 ARGS -o @OUT@ --outline ink)
# --silhouette-extractor gpu: the lines chosen in the vertex shader look like the CPU kind's
# (the built-in scene's report, without the option), outline pixel for outline pixel to 3%.
toon_render_test(silhouette-extractor-gpu RENDER BASELINE LOAD builtin
  ARGS -o @OUT@ --size 480x300 --report json --silhouette-extractor gpu
  CHECKS ${near_far}
    "silhouetteExtractor == 'gpu'" "the report says gpu"
    "builtin.silhouetteExtractor == 'cpu'" "without the option, cpu"
    "actors.0.lineWidth == builtin.actors.0.lineWidth" "the near outline is as wide as the CPU kind's"
    "actors.1.lineWidth == builtin.actors.1.lineWidth" "the far outline is as wide as the CPU kind's"
    "actors.0.outlinePixels >= builtin.actors.0.outlinePixels*0.97" "the near teapot has at least 97% of the CPU kind's outline pixels"
    "actors.0.outlinePixels <= builtin.actors.0.outlinePixels*1.03" "and at most 103%"
    "actors.1.outlinePixels >= builtin.actors.1.outlinePixels*0.97" "the far teapot has at least 97% of the CPU kind's outline pixels"
    "actors.1.outlinePixels <= builtin.actors.1.outlinePixels*1.03" "and at most 103%")
toon_render_test(silhouette-extractor-unknown ERROR "--silhouette-extractor 'cuda': must be one of cpu, gpu"
  EXIT 2 ARGS -o @OUT@ --silhouette-extractor cuda)
toon_render_test(outline-none RENDER
  ARGS -o @OUT@ --size 480x300 --report json --outline none
  CHECKS ${near_far}
    "outline == 'none'" "the report says none"
    "actors.0.lineWidth == null" "no line width"
    "actors.0.outlinePixels == 0" "no outline pixels on the near teapot"
    "actors.1.outlinePixels == 0" "no outline pixels on the far teapot"
    "actors.0.bands == 8" "the bands are as with an outline")
toon_render_test(outline-width RENDER
  ARGS -o @OUT@ --size 480x300 --report json --width-k 8 --min-width 2 --max-width 5
    --outline-color navy
  CHECKS ${near_far}
    "actors.0.lineWidth == 5" "8 / 1.4 is more than --max-width 5: the near line is 5 pixels"
    "actors.1.lineWidth == 2" "8 / 4.6 is less than --min-width 2: the far line is 2 pixels"
    "widthMapping.min == 2" "the width mapping's range is 2 to 5"
    "widthMapping.max == 5" "the width mapping's range is 2 to 5")
toon_render_test(color-by-point RENDER BASELINE
  ARGS @DATA@/sphere.vtp -o @OUT@ ${small} --color-by point:Elevation --colormap coolwarm
  CHECKS ${one_actor}
    "actors.0.colorArray == 'point:Elevation'" "coloured by the point array Elevation"
    "actors.0.levels > actors.0.bands" "the colour map adds shades to the bands")
toon_render_test(color-by-cell-by-name RENDER
  ARGS @DATA@/sphere.vtp -o @OUT@ ${small} --color-by CellIndex --colormap grey
  CHECKS
    "actors.0.colorArray == 'cell:CellIndex'" "a name that is no point array is found among the cell arrays")
toon_render_test(mapping-linear RENDER
  ARGS -o @OUT@ --size 480x300 --report json --band-mapping linear --near 1.5 --far 4.5
  CHECKS ${near_far}
    "bandMapping.mode == 'linear'" "the report says linear"
    "bandMapping.near == 1.5" "--near 1.5 is 1.5 scene sizes (the mapping is in the distance unit)"
    "bandMapping.far == 4.5" "--far 4.5 is 4.5 scene sizes (the mapping is in the distance unit)"
    "actors.0.bands == 8" "nearer than --near: --max-bands"
    "actors.1.bands == 2" "farther than --far: --min-bands")
toon_render_test(mapping-log RENDER
  ARGS -o @OUT@ --size 480x300 --report json --band-mapping log --near 1 --far 10
  CHECKS ${near_far}
    "bandMapping.mode == 'log'" "the report says log"
    "actors.0.relativeDistance > 1.3" "the near teapot is 1.3 to 1.5 scene sizes away"
    "actors.0.relativeDistance < 1.5" "the near teapot is 1.3 to 1.5 scene sizes away"
    "actors.1.relativeDistance > 4.4" "the far teapot is 4.4 to 4.7 scene sizes away"
    "actors.1.relativeDistance < 4.7" "the far teapot is 4.4 to 4.7 scene sizes away"
    "actors.0.bands == 7" "at 1.3 to 1.5: 2 + 6 (1 - log(d) / log 10) = 7.0 to 7.3, so 7 bands"
    "actors.1.bands == 4" "at 4.4 to 4.7: 2 + 6 (1 - log(d) / log 10) = 4.0 to 4.1, so 4 bands")
toon_render_test(world-units RENDER
  ARGS @DATA@/sphere.vtp -o @OUT@ ${small} --world-units --k 6
  CHECKS
    "distanceUnit == 1" "distances in world units"
    "bandMapping.k == 6" "K is 6 world units"
    "actors.0.bands == 3" "the sphere, 2.05 world units away, gets 6 / 2.05 = 2.9, so 3 bands")
toon_render_test(camera-explicit RENDER
  ARGS @DATA@/sphere.vtp -o @OUT@ ${small} --position 0,0,6 --focal-point 0,0,0 --view-up 0,1,0 --elevation 0
  CHECKS
    "camera.position.2 == 6" "the camera is where --position puts it"
    "camera.focalPoint.2 == 0" "it looks at --focal-point"
    "camera.viewUp.1 == 1" "with --view-up up"
    "actors.0.distance == 6" "the sphere is 6 away"
    "actors.0.bands == 3" "and gets 10.5 / (6 / 1.73) = 3.0 bands")
toon_render_test(camera-turned RENDER BASELINE
  ARGS @DATA@/teapot.stl -o @OUT@ ${small} --azimuth 60 --elevation 40 --zoom 0.8
  CHECKS
    "camera.position.0 > camera.focalPoint.0" "--azimuth 60 looks from the +x side, the spout's"
    "camera.position.1 > camera.focalPoint.1" "--elevation 40 looks down on it"
    "camera.viewAngle == 37.5" "--zoom 0.8 widens the view angle from 30 to 37.5 degrees")
toon_render_test(background RENDER
  ARGS @DATA@/sphere.vtp -o @OUT@ ${small} --background "#203040"
  CHECKS
    "image.corner.0 == 32" "the background is #203040: red 0x20"
    "image.corner.1 == 48" "green 0x30"
    "image.corner.2 == 64" "blue 0x40")
toon_render_test(size RENDER
  ARGS @DATA@/sphere.vtp -o @OUT@ --size 200x120 --report json
  CHECKS
    "image.width == 200" "the picture is 200 wide"
    "image.height == 120" "and 120 high"
    "width == 200" "as the report says")
toon_render_test(progress RENDER
  ARGS @DATA@/sphere.vtp -o @OUT@ ${small}
  ENVIRONMENT TOON_RENDER_PROGRESS_DELAY=0
  STDERR "toon-render: reading @DATA@/sphere.vtp" "toon-render: rendering 320x240" "done in")
toon_render_test(help
  ARGS --help
  STDOUT "Usage: toon-render" "--output" "--size" "--report" "--interactive" "--verbose"
    "--azimuth" "--elevation" "--zoom" "--position" "--focal-point" "--view-up" "--depth-step"
    "--side-step" "--keep-sizes" "--background" "--color " "--color-by" "--colormap" "--plain"
    "--band-mapping" "--k " "--near" "--far" "--min-bands" "--max-bands" "--bands "
    "--world-units" "--outline " "--width-k" "--min-width" "--max-width" "--outline-color"
    "screen (lines found in the rendered" "(default: 800x480)" "(default: silhouette)" ".vtp .vtu .vts .vtr .vti .vtm .vtk .stl .ply .obj .off")

#------------------------------------------------------------------------------
# Bad input: one line on stderr naming the problem, a non-zero exit code, no picture.
toon_render_test(missing-file ERROR "'@DATA@/missing.vtp': no such file"
  ARGS @DATA@/missing.vtp -o @OUT@)
toon_render_test(unknown-extension ERROR "unknown file type '.xyz'"
  ARGS @DATA@/model.xyz -o @OUT@)
toon_render_test(empty-file ERROR "the file is empty (0 bytes)"
  ARGS @DATA@/nothing.stl -o @OUT@)
toon_render_test(truncated-vtp ERROR "Error parsing XML"
  ARGS @DATA@/truncated.vtp -o @OUT@)
toon_render_test(truncated-vtk ERROR "Error reading ascii data"
  ARGS @DATA@/truncated.vtk -o @OUT@)
toon_render_test(truncated-stl ERROR "header counts 1000 triangles"
  ARGS @DATA@/truncated.stl -o @OUT@)
toon_render_test(truncated-ply ERROR "the file ends early: element 'vertex' (100 declared)"
  ARGS @DATA@/corrupt.ply -o @OUT@)
toon_render_test(corrupt-off ERROR "face 1 refers to vertex 99"
  ARGS @DATA@/corrupt.off -o @OUT@)
toon_render_test(garbage-vtu ERROR "not a VTK XML UnstructuredGrid file"
  ARGS @DATA@/garbage.vtu -o @OUT@)
toon_render_test(wrong-type-vtp ERROR "not a VTK XML PolyData file"
  ARGS @DATA@/wrongtype.vtp -o @OUT@)
toon_render_test(empty-dataset-vtp ERROR "No Points element"
  ARGS @DATA@/empty.vtp -o @OUT@)
toon_render_test(empty-dataset-vtk ERROR "the data set is empty (no points)"
  ARGS @DATA@/empty.vtk -o @OUT@)
toon_render_test(points-only ERROR "it has points only (100 points"
  ARGS @DATA@/points.vtp -o @OUT@)
toon_render_test(lines-only ERROR "it has lines but no surface cells"
  ARGS @DATA@/lines.vtp -o @OUT@)
toon_render_test(missing-array ERROR "--color-by 'Pressure': '@DATA@/sphere.vtp' has no point or cell array"
  ARGS @DATA@/sphere.vtp -o @OUT@ --color-by Pressure)
toon_render_test(missing-cell-array ERROR "has no cell array of that name"
  ARGS @DATA@/sphere.vtp -o @OUT@ --color-by cell:Elevation)
toon_render_test(one-bad-input ERROR "'@DATA@/missing.vtp': no such file"
  ARGS @DATA@/sphere.vtp @DATA@/missing.vtp -o @OUT@)
toon_render_test(size-zero ERROR "--size '0x0': each side must be 1 to 16384" EXIT 2
  ARGS -o @OUT@ --size 0x0)
toon_render_test(size-huge ERROR "--size '100000x100000': each side must be 1 to 16384" EXIT 2
  ARGS -o @OUT@ --size 100000x100000)
toon_render_test(size-malformed ERROR "not WIDTHxHEIGHT" EXIT 2
  ARGS -o @OUT@ --size large)
toon_render_test(interactive-no-display ERROR "--interactive needs a"
  ARGS -o @OUT@ --interactive
  ENVIRONMENT DISPLAY=)
if (TOONVTK_NEEDS_X_DISPLAY)
  toon_render_test(render-no-display ERROR "cannot render: no X display"
    ARGS -o @OUT@
    ENVIRONMENT DISPLAY=)
else ()
  message(STATUS "ToonVTK: toon-render-render-no-display left out: this VTK renders through "
    "${TOONVTK_OPENGL_BACKEND}, which needs no X display; toon-render-render-without-display "
    "checks that it renders without one instead")
  toon_render_test(render-without-display RENDER
    ARGS @DATA@/sphere.vtp -o @OUT@ ${small}
    ENVIRONMENT DISPLAY=
    CHECKS ${one_actor})
endif ()
toon_render_test(unknown-option ERROR "unknown option '--frobnicate'" EXIT 2
  ARGS -o @OUT@ --frobnicate)
toon_render_test(bad-number ERROR "--bands 'many': not a whole number" EXIT 2
  ARGS -o @OUT@ --bands many)
toon_render_test(number-out-of-range ERROR "--bands '100': must be 1 to 64" EXIT 2
  ARGS -o @OUT@ --bands 100)
toon_render_test(missing-value ERROR "--k needs a value" EXIT 2
  ARGS -o @OUT@ --k)
toon_render_test(unknown-colormap ERROR "--colormap 'jet': must be one of viridis" EXIT 2
  ARGS -o @OUT@ --colormap jet)
toon_render_test(bad-color ERROR "--background 'purplish': not a colour" EXIT 2
  ARGS -o @OUT@ --background purplish)
toon_render_test(min-stroke-negative ERROR "--min-stroke '-1': must be 0 to 100000" EXIT 2
  ARGS -o @OUT@ --min-stroke -1)
toon_render_test(min-stroke-not-number ERROR "--min-stroke 'long': not a number" EXIT 2
  ARGS -o @OUT@ --min-stroke long)
toon_render_test(smooth-silhouettes-hull ERROR "--smooth-silhouettes draws silhouette lines: it needs --outline silhouette, not hull" EXIT 2
  ARGS -o @OUT@ --outline hull --smooth-silhouettes)
toon_render_test(smooth-silhouettes-gpu ERROR "--smooth-silhouettes are found on the host: it needs --silhouette-extractor cpu, not gpu" EXIT 2
  ARGS -o @OUT@ --smooth-silhouettes --silhouette-extractor gpu)
toon_render_test(min-above-max ERROR "--min-bands 6 is more than --max-bands 3" EXIT 2
  ARGS -o @OUT@ --min-bands 6 --max-bands 3)
toon_render_test(position-alone ERROR "--position and --focal-point go together" EXIT 2
  ARGS -o @OUT@ --position 0,0,5)
toon_render_test(output-not-png ERROR "the name must end in .png" EXIT 2
  ARGS -o ${toon_render_out}/picture.jpg)
toon_render_test(output-folder-missing ERROR "no folder"
  ARGS -o ${toon_render_out}/no-such-folder/picture.png)
toon_render_test(view-up-along-view ERROR "--view-up 0,0,1 is zero or along the view direction" EXIT 2
  ARGS -o @OUT@ --view-up 0,0,1)
toon_render_test(camera-on-focal-point ERROR "--position and --focal-point are the same point" EXIT 2
  ARGS -o @OUT@ --position 1,2,3 --focal-point 1,2,3)
toon_render_test(elevation-out-of-range ERROR "--elevation '90': must be -89 to 89" EXIT 2
  ARGS -o @OUT@ --elevation 90)

#------------------------------------------------------------------------------
# Option files: --write-config writes the options in effect, --config reads them back.
file(WRITE "${toon_render_out}/unknown-key.toml" "# a typo\nbnds = 3\n")
toon_render_test(config-write RENDER SAVE
  ARGS @DATA@/torus.vtk -o @OUT@ --size 160x100 --report json --elevation 35 --bands 3
    --background "#1e2a38" --outline-color white --write-config ${toon_render_out}/round-trip.toml
  CHECKS "actors.0.bands == 3" "--bands 3 is in effect")
toon_render_test(config-read RENDER SAME_AS config-write
  ARGS --config ${toon_render_out}/round-trip.toml -o @OUT@
  CHECKS
    "actors.0.file == config-write.actors.0.file" "the file named in the option file is read"
    "actors.0.bands == 3" "--bands 3 comes from the option file"
    "image.corner.0 == config-write.image.corner.0" "so does the background"
    "camera.position.1 == config-write.camera.position.1" "and the camera")
toon_render_test(config-missing ERROR "--config '@DATA@/none.toml': cannot read the file" EXIT 1
  ARGS -o @OUT@ --config @DATA@/none.toml)
toon_render_test(config-unknown-key ERROR "unknown option 'bnds'" EXIT 2
  ARGS -o @OUT@ --config ${toon_render_out}/unknown-key.toml)
toon_render_test(write-config-folder-missing ERROR "no folder" EXIT 1
  ARGS -o @OUT@ --write-config ${toon_render_out}/no-such-folder/options.toml)

#------------------------------------------------------------------------------
# Camera paths: the bands and lines follow the distance along a dolly.
set(dolly_checks
  "frames.# == 30" "30 frames are reported"
  "frames.0.actors.0.bands == 8" "at 1 scene size the teapot gets 8 bands"
  "frames.29.actors.0.bands == 2" "at 5 scene sizes, 2"
  "frames.29.actors.0.lineWidth < frames.0.actors.0.lineWidth" "its line thins as it retreats"
  "frames.29.actors.0.relativeDistance > frames.0.actors.0.relativeDistance*4" "it is moved 1 to 5 scene sizes away")
foreach (k RANGE 0 28)
  math(EXPR next "${k} + 1")
  list(APPEND dolly_checks
    "frames.${k}.actors.0.bands >= frames.${next}.actors.0.bands"
    "the band count does not rise from frame ${k} to frame ${next}")
endforeach ()
toon_render_test(dolly RENDER FRAMES 30
  ARGS @DATA@/teapot.stl -o @OUT@ --size 160x100 --report json --frames 30 --dolly 1,5
  CHECKS ${dolly_checks})
# The same dolly with the view kept (--dolly-zoom), so that the picture changes through the
# bands only, without outlines (their width is drawn in whole pixels and steps at every half
# pixel, smooth transitions or not): band changes that land on single frames, then blended.
set(dolly_zoom --size 160x100 --report json --frames 30 --dolly 1,5 --dolly-zoom --outline none)
toon_render_test(dolly-steps RENDER FRAMES 30 SAVE
  ARGS @DATA@/teapot.stl -o @OUT@ ${dolly_zoom}
  CHECKS "frames.12.actors.0.bands == 5" "the band count is a whole number (frame 12: 5)")
toon_render_test(dolly-smooth RENDER FRAMES 30 LOAD dolly-steps
  ARGS @DATA@/teapot.stl -o @OUT@ ${dolly_zoom} --smooth-transitions
  CHECKS
    "frames.12.actors.0.bands != 5" "the band count is blended (frame 12: between 5 and 6)"
    "sequence.maxChange*3 <= dolly-steps.sequence.maxChange" "no frame jumps: the largest change from one frame to the next is at most a third of that without --smooth-transitions")
# The same two runs with the default outline, whose lines are as wide as the mapping says,
# fractions included, so their width no longer steps. The line still changes the picture
# from frame to frame, smooth transitions or not (it moves with the view and thins by 0.2 px
# a frame), so the largest change falls by less than a third; its jumps above the changes
# around them do.
set(dolly_outline --size 160x100 --report json --frames 30 --dolly 1,5 --dolly-zoom)
toon_render_test(dolly-steps-outline RENDER FRAMES 30 SAVE
  ARGS @DATA@/teapot.stl -o @OUT@ ${dolly_outline}
  CHECKS "frames.12.actors.0.bands == 5" "the band count is a whole number (frame 12: 5)")
toon_render_test(dolly-smooth-outline RENDER FRAMES 30 LOAD dolly-steps-outline
  ARGS @DATA@/teapot.stl -o @OUT@ ${dolly_outline} --smooth-transitions
  CHECKS
    "frames.12.actors.0.bands != 5" "the band count is blended (frame 12: between 5 and 6)"
    "sequence.maxChange < dolly-steps-outline.sequence.maxChange" "the largest change from one frame to the next is smaller than without --smooth-transitions"
    "sequence.maxJump*3 <= dolly-steps-outline.sequence.maxJump" "no frame jumps: the largest rise of a change above the changes around it is at most a third of that without --smooth-transitions")
toon_render_test(frames-progress RENDER FRAMES 4
  ARGS @DATA@/sphere.vtp -o @OUT@ --size 160x100 --frames 4 --orbit 90
  ENVIRONMENT TOON_RENDER_PROGRESS_DELAY=0
  STDERR "toon-render: rendering 4 frames 160x100" "frame 1 of 4" "s left" "done in")
if (TOONVTK_FFPROBE)
  toon_render_test(movie RENDER MOVIE
    ARGS -o @OUT@ --size 160x100 --report json --frames 12 --orbit 60
    CHECKS
      "movie.codec == 'theora'" "ffprobe reads a Theora movie"
      "movie.width == 160" "160 pixels wide"
      "movie.height == 100" "100 high"
      "movie.duration == 0.48" "12 frames at 25 a second"
      "movie.packets == 12" "the movie holds all 12 frames"
      "movie.frames == movie.pictures" "ffprobe decodes every frame that is not a repeat of the one before (the built-in scene turns out of view: its last frames are blank, and Theora stores a frame like the one before as an empty packet, which ffmpeg shows again but neither decodes nor counts)"
      "frames.# == 12" "the report has the 12 frames"
      "frames.0.file == null" "a movie frame is no file of its own"
      "frames.11.camera.position.0 > frames.0.camera.position.0" "the camera turns")
  # A teapot that turns in view: every frame differs, so ffprobe decodes all of them.
  toon_render_test(movie-every-frame RENDER MOVIE
    ARGS @DATA@/teapot.stl -o @OUT@ --size 160x100 --report json --frames 12 --orbit 60
    CHECKS
      "movie.packets == 12" "the movie holds all 12 frames"
      "movie.repeats == 0" "no frame repeats the one before"
      "movie.frames == 12" "ffprobe decodes all 12")
endif ()

# Bad camera paths and frame counts: exit code 2, one line, no frame left behind.
file(MAKE_DIRECTORY "${toon_render_out}/frames-blocked-0002.png")
# It renders two frames before the error: on a loaded machine that takes over the second
# after which progress lines start, and the error would not be stderr's only line.
toon_render_test(frames-blocked ERROR "cannot write '${toon_render_out}/frames-blocked-0002.png'"
  EXIT 1 FRAMES 4
  ARGS -o @OUT@ --size 160x100 --frames 4 --orbit 30
  ENVIRONMENT TOON_RENDER_PROGRESS_DELAY=600)
toon_render_test(frames-zero ERROR "--frames '0': must be 1 to 100000" EXIT 2
  ARGS -o @OUT@ --frames 0)
toon_render_test(frames-not-number ERROR "--frames 'many': not a whole number" EXIT 2
  ARGS -o @OUT@ --frames many)
toon_render_test(frames-no-number-in-name ERROR "3 frames need a frame number in the name" EXIT 2
  ARGS -o @OUT@ --frames 3 --orbit 30)
toon_render_test(path-one-frame ERROR "--orbit moves the camera over several frames" EXIT 2
  ARGS -o @OUT@ --orbit 30)
toon_render_test(dolly-zero ERROR "--dolly '0,5': each must be larger than 0" EXIT 2
  ARGS -o @OUT@ --frames 3 --dolly 0,5)
toon_render_test(dolly-malformed ERROR "--dolly '3': not two numbers FROM,TO" EXIT 2
  ARGS -o @OUT@ --frames 3 --dolly 3)
toon_render_test(frames-folder-missing ERROR "no folder" EXIT 1 FRAMES 3
  ARGS -o ${toon_render_out}/no-such-folder/frame-%04d.png --frames 3 --orbit 30)
toon_render_test(movie-folder-missing ERROR "no folder" EXIT 1
  ARGS -o ${toon_render_out}/no-such-folder/movie.ogv --frames 3 --orbit 30)

#------------------------------------------------------------------------------
# Smooth silhouettes and short strokes on a stand-in for a scanned mesh (scan.ply: a lumpy
# sphere of 81,920 triangles with per-point noise). Every line along mesh edges
# (--min-stroke 0), the default (strokes under 8 pixels dropped), and smooth silhouettes with
# the default: each step has fewer outline pixels, the dashes of the bumps, while the contour
# stays inked (the smooth test's coverage).
toon_render_test(scan-every-stroke RENDER BASELINE
  ARGS @DATA@/scan.ply -o @OUT@ ${small} --azimuth 30 --min-stroke 0
  CHECKS
    "actors.0.outlinePixels > 4300" "every dash of the bumps is drawn: more than 4,300 outline pixels")
toon_render_test(scan-default-strokes RENDER BASELINE
  ARGS @DATA@/scan.ply -o @OUT@ ${small} --azimuth 30
  CHECKS
    "actors.0.outlinePixels < 3800" "strokes under 8 pixels dropped: fewer than 3,800 outline pixels")
toon_render_test(scan-smooth-silhouettes RENDER BASELINE
  ARGS @DATA@/scan.ply -o @OUT@ ${small} --azimuth 30 --smooth-silhouettes
  CHECKS
    "actors.0.outlinePixels < 3000" "smooth silhouettes, short strokes dropped: fewer than 3,000 outline pixels"
    "actors.0.outlinePixels > 2000" "the contour is still inked: more than 2,000 outline pixels")
