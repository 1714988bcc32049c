cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK package looks for MPI::MPI_C.
project(diaphane VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DIAPHANE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DIAPHANE_BUILD_TESTS "Build the test suite" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DiaphaneFlags)
# Install locations (bin, share, share/man) for the package (packaging/).
include(GNUInstallDirs)

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(PNG REQUIRED)
# libepoxy: the GL loader of render/ (serves EGL and Qt contexts alike).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET GLOBAL epoxy)
# Qt 6 Widgets for ui/ and the diaphane application; Concurrent runs loads off the UI thread.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Concurrent)

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(ui)
add_subdirectory(app)
# The Debian package: desktop files, icons, man pages and CPack (after the targets it installs).
add_subdirectory(packaging)

if(DIAPHANE_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()
