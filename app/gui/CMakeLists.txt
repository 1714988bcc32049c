# diaphane: the desktop application. Thin: arguments, the main window, the event loop.
add_executable(diaphane main.cpp)
target_link_libraries(diaphane PRIVATE diaphane_ui diaphane_warnings)
target_compile_definitions(diaphane PRIVATE DIAPHANE_VERSION="${PROJECT_VERSION}")
