# Projects and export (issue 8): project files, movies, screenshots, and the CLI's --project.
# Included from tests/CMakeLists.txt.
add_library(diaphane_project_test_support STATIC
    Mp4Probe.cpp
    ProjectTestSupport.cpp
)
target_include_directories(diaphane_project_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(diaphane_project_test_support
    PUBLIC diaphane_test_support diaphane_core GTest::gtest
    PRIVATE PkgConfig::FFMPEG diaphane_warnings)

add_executable(project_tests
    MovieTest.cpp
    ProjectTest.cpp
)
target_link_libraries(project_tests PRIVATE diaphane_project_test_support diaphane_export
                      GTest::gtest_main diaphane_warnings)
gtest_discover_tests(project_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS project)

if(TARGET diaphane-cli)
    add_executable(project_cli_tests ProjectCliTest.cpp)
    target_link_libraries(project_cli_tests PRIVATE diaphane_project_test_support diaphane_export
                          GTest::gtest_main diaphane_warnings)
    target_compile_definitions(project_cli_tests PRIVATE DIAPHANE_CLI="$<TARGET_FILE:diaphane-cli>")
    add_dependencies(project_cli_tests diaphane-cli)
    gtest_discover_tests(project_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS project)
endif()

# The application's side: ProjectController and ExportController without a window (offscreen).
if(TARGET diaphane_ui AND TARGET diaphane-cli)
    add_executable(project_gui_tests ProjectGuiTest.cpp ProjectGuiTestMain.cpp)
    target_link_libraries(project_gui_tests PRIVATE diaphane_ui diaphane_project_test_support
                          GTest::gtest diaphane_warnings)
    target_compile_definitions(project_gui_tests PRIVATE DIAPHANE_CLI="$<TARGET_FILE:diaphane-cli>")
    add_dependencies(project_gui_tests diaphane-cli)
    gtest_discover_tests(project_gui_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "project;gui")
endif()
