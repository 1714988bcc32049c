# diaphane_export: movies of a scene (camera paths, MP4 through FFmpeg, PNG sequences). Qt-free;
# FFmpeg's libraries are private to src/Mp4Writer.cpp and never reach include/export/.
# GLOBAL: the tests decode movies with the same libraries.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libavutil
                  libswscale)

add_library(diaphane_export STATIC
    src/CameraPath.cpp
    src/MovieExporter.cpp
    src/Mp4Writer.cpp
    src/PngSequenceWriter.cpp
    src/Screenshot.cpp
)
target_include_directories(diaphane_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(diaphane_export
    PUBLIC diaphane_core
    PRIVATE PkgConfig::FFMPEG diaphane_warnings
)

# diaphane_project_io: a project's data through io/ (export/ProjectVolume.h), one mapping for the
# CLI and the application.
add_library(diaphane_project_io STATIC src/ProjectVolume.cpp)
target_include_directories(diaphane_project_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(diaphane_project_io
    PUBLIC diaphane_core diaphane_io
    PRIVATE diaphane_warnings
)
