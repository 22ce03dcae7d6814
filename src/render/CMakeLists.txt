# The off-screen renderer (issue 3): robot scenes and 2-D plots as RGB8 images and PNG bytes.
# OpenGL 4.5 core through OSMesa (llvmpipe), text with FreeType, PNG with libpng. No file I/O:
# the DejaVu fonts are embedded in the library at build time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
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
  annotate.cpp
  ball_pictures.cpp
  canvas.cpp
  colour_scale.cpp
  certify_map.cpp
  fonts.cpp
  frame_pipeline.cpp
  image.cpp
  mesh.cpp
  osmesa_context.cpp
  path_picture.cpp
  plot.cpp
  renderer.cpp
  scene.cpp
  workspace_picture.cpp)
add_library(hexaglide::render ALIAS hexaglide_render)
target_include_directories(hexaglide_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hexaglide_render
  PUBLIC hexaglide::core
  PRIVATE PkgConfig::OSMESA Freetype::Freetype PNG::PNG Threads::Threads hexaglide_warnings)
set_target_properties(hexaglide_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
# fonts.cpp pulls the font files in with the assembler's .incbin.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/fonts.cpp PROPERTIES
  COMPILE_DEFINITIONS "HEXAGLIDE_FONT_SANS=\"${HEXAGLIDE_FONT_DIR}/DejaVuSans.ttf\";HEXAGLIDE_FONT_BOLD=\"${HEXAGLIDE_FONT_DIR}/DejaVuSans-Bold.ttf\""
  OBJECT_DEPENDS "${HEXAGLIDE_FONT_DIR}/DejaVuSans.ttf;${HEXAGLIDE_FONT_DIR}/DejaVuSans-Bold.ttf")
