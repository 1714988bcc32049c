find_package(nlohmann_json REQUIRED)

# diaphane_bench: the `bench` subcommand (the only place VTK is linked).
add_subdirectory(bench)

add_executable(diaphane-cli
    cli/Args.cpp
    cli/BenchCommand.cpp
    cli/ConvertCommand.cpp
    cli/InfoCommand.cpp
    cli/InterruptScope.cpp
    cli/MovieCommand.cpp
    cli/PacsCommand.cpp
    cli/RenderCommand.cpp
    cli/SceneSource.cpp
    cli/StreamedRender.cpp
    cli/StderrProgress.cpp
    cli/TemplatesCommand.cpp
    cli/main.cpp
)
target_link_libraries(diaphane-cli PRIVATE diaphane_core diaphane_io diaphane_render
                      nlohmann_json::nlohmann_json diaphane_warnings)
target_link_libraries(diaphane-cli PRIVATE diaphane_bench)
target_compile_definitions(diaphane-cli PRIVATE DIAPHANE_VERSION="${PROJECT_VERSION}")
# render/movie --project: projects, their data through io/, movies and screenshots.
target_link_libraries(diaphane-cli PRIVATE diaphane_export diaphane_project_io)

# pacs echo|find|get: DICOM networking (core/pacs).
target_link_libraries(diaphane-cli PRIVATE diaphane_pacs)

# diaphane: the desktop application (ui/).
add_subdirectory(gui)

# Installed by the Debian package (packaging/); the GUI once app/gui defines it.
install(TARGETS diaphane-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET diaphane)
    install(TARGETS diaphane RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# diaphane-gpubench: GPU timings on a bare GPU machine (issue 20); core and render only, so
# scripts/gpubench-bundle.sh can carry it with its few shared libraries.
if(TARGET diaphane_render)
    add_executable(diaphane-gpubench gpubench/main.cpp gpubench/RawNrrd.cpp)
    target_link_libraries(diaphane-gpubench PRIVATE diaphane_core diaphane_render
                          diaphane_warnings)
    target_link_options(diaphane-gpubench PRIVATE -static-libstdc++ -static-libgcc)
endif()
