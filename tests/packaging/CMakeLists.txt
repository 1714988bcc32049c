# The Debian package end to end: cpack in this build tree (the targets are built already, so it
# only installs and packs), dpkg -x into a temporary root, and the programs run from there.
if(TARGET diaphane-cli)
    if(TARGET diaphane)
        set(expect_gui 1)
    else()
        set(expect_gui 0)
    endif()
    add_test(NAME packaging_deb
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh
                ${CMAKE_BINARY_DIR} ${PROJECT_VERSION} ${expect_gui})
    set_tests_properties(packaging_deb PROPERTIES LABELS packaging TIMEOUT 600)
endif()
