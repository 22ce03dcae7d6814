# The off-screen renderer: robot scenes and 2-D plots as RGB8 images and PNG bytes.
# OpenGL 4.5 core through OSMesa (llvmpipe), text with FreeType, PNG with libpng. No file I/O:
# the DejaVu fonts are embedded in the library at build time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)
# libOSMesa is loaded with dlopen by the first picture (gl/osmesa_context.cpp), not linked: it
# brings all of LLVM, whose loading and relocation cost every run ~50 ms and ~50 MB. Only its
# headers are used at build time; the soname to load is read from the development library.
find_library(HEXAGLIDE_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
file(READ_ELF "${HEXAGLIDE_OSMESA_LIBRARY}" SONAME osmesa_soname CAPTURE_ERROR osmesa_elf_error)
if(NOT osmesa_soname)
  set(osmesa_soname "libOSMesa.so.8")
endif()
set(HEXAGLIDE_OSMESA_SONAME "${osmesa_soname}" CACHE STRING "The OSMesa library the renderer loads at run time")
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

set(HEXAGLIDE_FONT_DIR "/usr/share/fonts/truetype/dejavu" CACHE PATH
    "Folder with DejaVuSans.ttf and DejaVuSans-Bold.ttf (Debian package fonts-dejavu-core)")
foreach(font DejaVuSans.ttf DejaVuSans-Bold.ttf)
  if(NOT EXISTS "${HEXAGLIDE_FONT_DIR}/${font}")
    message(FATAL_ERROR "hexaglide_render needs ${HEXAGLIDE_FONT_DIR}/${font}: install the Debian "
                        "package fonts-dejavu-core or set HEXAGLIDE_FONT_DIR")
  endif()
endforeach()

# Listed one by one: a missing file stops the configuration instead of leaving it out.
add_library(hexaglide_render STATIC
  gl/frame_pipeline.cpp
  gl/huge_page_heap.cpp
  gl/mesh.cpp
  gl/osmesa_context.cpp
  gl/pixel_box.cpp
  gl/renderer.cpp
  gl/scene.cpp
  pictures/accuracy_map.cpp
  pictures/annotate.cpp
  pictures/ball_pictures.cpp
  pictures/certify_map.cpp
  pictures/map_parts.cpp
  pictures/path_picture.cpp
  pictures/plot.cpp
  pictures/plot_panels.cpp
  pictures/robot_panels.cpp
  pictures/stacked_bars.cpp
  pictures/workspace_picture.cpp
  raster/canvas.cpp
  raster/colour_scale.cpp
  raster/fonts.cpp
  raster/image.cpp)
add_library(hexaglide::render ALIAS hexaglide_render)
hexaglide_precompile(hexaglide_render <Eigen/Dense> <string> <vector>)
target_include_directories(hexaglide_render PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# The renderer's own headers, by room: gl/ (OpenGL through OSMesa: the context, meshes, the
# robot scenes, the frame pipeline), raster/ (pixels: canvas, fonts, PNG, colour scales),
# pictures/ (the figures built from both: labels on the robot, plots, workspace, path, ball,
# certify map).
target_include_directories(hexaglide_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexaglide_render
  PUBLIC hexaglide::core
  PRIVATE Freetype::Freetype PNG::PNG Threads::Threads ${CMAKE_DL_LIBS} hexaglide_warnings)
target_include_directories(hexaglide_render PRIVATE ${OSMESA_INCLUDE_DIRS})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/gl/osmesa_context.cpp PROPERTIES
  COMPILE_DEFINITIONS "HEXAGLIDE_OSMESA_SONAME=\"${HEXAGLIDE_OSMESA_SONAME}\"")
set_target_properties(hexaglide_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
# raster/fonts.cpp pulls the font files in with the assembler's .incbin.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/raster/fonts.cpp PROPERTIES
  COMPILE_DEFINITIONS "HEXAGLIDE_FONT_SANS=\"${HEXAGLIDE_FONT_DIR}/DejaVuSans.ttf\";HEXAGLIDE_FONT_BOLD=\"${HEXAGLIDE_FONT_DIR}/DejaVuSans-Bold.ttf\""
  OBJECT_DEPENDS "${HEXAGLIDE_FONT_DIR}/DejaVuSans.ttf;${HEXAGLIDE_FONT_DIR}/DejaVuSans-Bold.ttf")
