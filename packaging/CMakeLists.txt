# The Debian package (docs/PACKAGING.md): desktop integration, the icon in every size, the man
# pages, the package's docs, and CPack's DEB settings. Added from the top level after app/, so
# the binaries' install() rules (app/CMakeLists.txt) are already known.

# The application's id: the .desktop file, the metainfo, the icon and the MIME package share it.
set(DIAPHANE_APP_ID org.diaphane.Diaphane)
set(pkg_doc_dir ${CMAKE_INSTALL_DATADIR}/doc/diaphane)

install(FILES ${DIAPHANE_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${DIAPHANE_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES diaphane-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${DIAPHANE_APP_ID}.xml)

# The icon: the hand-drawn SVG, and PNGs rendered from it at build time by rsvg-convert.
set(icon_svg ${PROJECT_SOURCE_DIR}/resources/icons/diaphane.svg)
install(FILES ${icon_svg} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME ${DIAPHANE_APP_ID}.svg)
find_program(RSVG_CONVERT rsvg-convert)
set(generated)
if(RSVG_CONVERT)
    foreach(size IN ITEMS 16 22 24 32 48 64 128 256)
        set(dir ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size})
        add_custom_command(OUTPUT ${dir}/${DIAPHANE_APP_ID}.png
            COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
            COMMAND ${RSVG_CONVERT} -w ${size} -h ${size} -o ${dir}/${DIAPHANE_APP_ID}.png
                    ${icon_svg}
            DEPENDS ${icon_svg} VERBATIM)
        list(APPEND generated ${dir}/${DIAPHANE_APP_ID}.png)
        install(FILES ${dir}/${DIAPHANE_APP_ID}.png
                DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
    endforeach()
else()
    message(WARNING "rsvg-convert (librsvg2-bin) not found: the package gets the SVG icon only "
                    "(bash scripts/setup.sh installs it)")
endif()

# Man pages and the changelog, compressed as Debian policy asks (gzip -9n: no name, no time).
find_program(GZIP gzip REQUIRED)
function(diaphane_gzip source out_var)
    get_filename_component(name ${source} NAME)
    set(copy ${CMAKE_CURRENT_BINARY_DIR}/gz/${name})
    add_custom_command(OUTPUT ${copy}.gz
        COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${copy}
        COMMAND ${GZIP} -9nf ${copy}
        DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source} VERBATIM)
    set(${out_var} ${copy}.gz PARENT_SCOPE)
endfunction()
diaphane_gzip(man/diaphane-cli.1 cli_man)
install(FILES ${cli_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
list(APPEND generated ${cli_man})
if(TARGET diaphane)
    diaphane_gzip(man/diaphane.1 gui_man)
    install(FILES ${gui_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
    list(APPEND generated ${gui_man})
endif()
diaphane_gzip(changelog changelog)
install(FILES ${changelog} copyright DESTINATION ${pkg_doc_dir})
list(APPEND generated ${changelog})
add_custom_target(diaphane_package_files ALL DEPENDS ${generated})

# Data under resources/ that the programs read at run time (the shaders are compiled into the
# binaries and stay out): example projects and presets, where the tree has them.
foreach(data IN ITEMS examples presets)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/${data}/
            DESTINATION ${CMAKE_INSTALL_DATADIR}/diaphane/${data} OPTIONAL)
endforeach()

# CPack: one .deb, "diaphane", with every installed file.
set(CPACK_GENERATOR DEB)
set(CPACK_SOURCE_GENERATOR "")
set(CPACK_PACKAGE_NAME diaphane)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "Diaphane developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "volume renderer with light scattering by scatterer templates")
# The long description; CPACK_PACKAGE_DESCRIPTION_SUMMARY is its synopsis line.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Diaphane renders CT and MR DICOM series and colour cryosection volumes
(Visible-Korean-style slice stacks) with physically motivated light
scattering: each material's scattering is precomputed as a scatterer
template and applied while ray casting, on the GPU (OpenGL 4.5) or the CPU.
.
The package has the Qt desktop application, diaphane, and the headless
command line tool, diaphane-cli, which renders, inspects data and builds
scatterer templates without a display.")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "Diaphane developers <diaphane@example.org>")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Library dependencies come from dpkg-shlibdeps on the installed binaries; the explicit ones are
# what is only loaded at run time: Mesa's GL/EGL drivers (llvmpipe when there is no GPU driver).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri")
if(TARGET diaphane)
    # Wayland sessions: Qt's own platform plugin (else Qt runs through XWayland).
    set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-wayland")
endif()
set(CPACK_STRIP_FILES ON)
# Stripped as dh_strip does: without the compilers' .comment notes either.
foreach(program IN ITEMS diaphane-cli diaphane)
    if(TARGET ${program})
        install(CODE "if(CMAKE_INSTALL_DO_STRIP)
            execute_process(COMMAND \"${CMAKE_OBJCOPY}\" --remove-section=.comment
                \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/${program}\"
                COMMAND_ERROR_IS_FATAL ANY)
        endif()")
    endif()
endforeach()
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
include(CPack)
