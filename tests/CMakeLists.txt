include(GoogleTest)

# Where tests find the real data corpora (../shared/data next to the checkout by default).
set(DIAPHANE_TEST_DATA_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/data")
get_filename_component(DIAPHANE_TEST_DATA_DEFAULT "${DIAPHANE_TEST_DATA_DEFAULT}" ABSOLUTE)

add_library(diaphane_test_support STATIC support/TestSupport.cpp)
target_include_directories(diaphane_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(diaphane_test_support PUBLIC diaphane_core GTest::gtest diaphane_warnings)
target_compile_definitions(diaphane_test_support PUBLIC
    DIAPHANE_TEST_DATA_DEFAULT="${DIAPHANE_TEST_DATA_DEFAULT}"
    DIAPHANE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(core_tests
    core/AutoExposureTest.cpp
    core/BrickCacheTest.cpp
    core/ChandrasekharTest.cpp
    core/ClassificationTest.cpp
    core/ClippingTest.cpp
    core/CutMaskTest.cpp
    core/DiscreteOrdinatesTest.cpp
    core/FluenceSolverTest.cpp
    core/GradientVolumeTest.cpp
    core/ImageMetricsTest.cpp
    core/ImageTest.cpp
    core/IntensityProjectionTest.cpp
    core/KeyLightTest.cpp
    core/LabelRenderTest.cpp
    core/LightVolumeTest.cpp
    core/MaterialFromPointTest.cpp
    core/MeasurementsTest.cpp
    core/ParallelTest.cpp
    core/PathTracerTest.cpp
    core/PhantomTest.cpp
    core/PreparedFluenceTest.cpp
    core/PreparedSceneTest.cpp
    core/PhotonTallyTest.cpp
    core/RayCasterTest.cpp
    core/SliceViewsTest.cpp
    core/SurfacePickTest.cpp
    core/TemplateGeneratorTest.cpp
    core/TemplateRenderTest.cpp
    core/ToneCurveTest.cpp
    core/VolumeAxesTest.cpp
    core/VolumeTest.cpp
)
target_link_libraries(core_tests PRIVATE diaphane_test_support GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

if(TARGET diaphane-cli)
    add_executable(cli_tests cli/CliTest.cpp)
    target_link_libraries(cli_tests PRIVATE diaphane_test_support GTest::gtest_main)
    target_compile_definitions(cli_tests PRIVATE DIAPHANE_CLI="$<TARGET_FILE:diaphane-cli>"
        DIAPHANE_VERSION_FOR_TEST="${PROJECT_VERSION}")
    add_dependencies(cli_tests diaphane-cli)
    gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
endif()

# The GPU renderer against the CPU reference on Mesa's llvmpipe (headless EGL). Run under
# xvfb-run by scripts/test.sh; each test skips with the reason when no 4.5 context exists.
if(TARGET diaphane_render)
    find_program(GLSLANG_VALIDATOR glslangValidator)
    add_executable(render_tests
        render/ClassificationTableTest.cpp
        render/ErrorTest.cpp
        render/GlTestSupport.cpp
        render/GpuFluenceTest.cpp
        render/GpuLightVolumeBuildTest.cpp
        render/GpuLightVolumeTest.cpp
        render/GpuTransmittanceTest.cpp
        render/GpuVsCpuTest.cpp
        render/LifetimeTest.cpp
        render/PresentTest.cpp
        render/ProgressiveTest.cpp
        render/RendererTest.cpp
        render/ShaderTest.cpp
        render/UploadTest.cpp
    )
    target_link_libraries(render_tests PRIVATE diaphane_render diaphane_io diaphane_test_support
                          GTest::gtest_main diaphane_warnings)
    target_compile_definitions(render_tests PRIVATE
        DIAPHANE_SHADER_DIR="${DIAPHANE_SHADER_DIR}"
        DIAPHANE_GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}")
    gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
    if(TARGET diaphane-cli)
        add_executable(render_cli_tests render/GpuCliTest.cpp)
        target_link_libraries(render_cli_tests PRIVATE diaphane_test_support GTest::gtest_main
                              diaphane_warnings)
        target_compile_definitions(render_cli_tests PRIVATE
            DIAPHANE_CLI="$<TARGET_FILE:diaphane-cli>")
        add_dependencies(render_cli_tests diaphane-cli)
        gtest_discover_tests(render_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
    endif()
endif()

# Projects, movies and screenshots (issue 8).
add_subdirectory(project)

# diaphane-cli bench: a tiny run's files, columns and values, and the benchmark's own pieces.
# Timings are measured by the benchmark, never asserted here.
if(TARGET diaphane-cli AND TARGET diaphane_bench)
    add_executable(bench_tests bench/BenchTest.cpp)
    target_link_libraries(bench_tests PRIVATE diaphane_bench diaphane_test_support
                          GTest::gtest_main diaphane_warnings)
    target_compile_definitions(bench_tests PRIVATE DIAPHANE_CLI="$<TARGET_FILE:diaphane-cli>")
    add_dependencies(bench_tests diaphane-cli)
    gtest_discover_tests(bench_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS bench TIMEOUT 900)
endif()

# core/ stays free of Qt, OpenGL and VTK (its io/ readers aside).
add_test(NAME core_layering
    COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckLayering.cmake)
set_tests_properties(core_layering PROPERTIES LABELS core)

# File readers (core/io): the corpora under ../shared/data and Debian's pydicom test files,
# plus synthetic files written to a temporary folder.
if(TARGET diaphane_io)
    find_package(nlohmann_json REQUIRED)
    find_package(TIFF REQUIRED)
    find_package(JPEG REQUIRED)
    find_package(ZLIB REQUIRED)
    find_package(DCMTK REQUIRED CONFIG)
    add_executable(io_tests
        io/BudgetTest.cpp
        io/DicomRleTest.cpp
        io/DicomSyntheticTest.cpp
        io/DicomTest.cpp
        io/DicomTextTest.cpp
        io/DicomVoxelsTest.cpp
        io/DicomWriter.cpp
        io/ExampleExposureTest.cpp
        io/IoTestUtil.cpp
        io/LabelDataTest.cpp
        io/LabelMapDetectionTest.cpp
        io/LabelTableTest.cpp
        io/ModalityInferenceTest.cpp
        io/ResearchFormatTest.cpp
        io/SceneFramingTest.cpp
        io/SliceSpacingTest.cpp
        io/SliceStackTest.cpp
    )
    target_link_libraries(io_tests PRIVATE diaphane_io_internal diaphane_test_support
                          GTest::gtest_main DCMTK::dcmdata TIFF::TIFF JPEG::JPEG ZLIB::ZLIB
                          diaphane_warnings)
    gtest_discover_tests(io_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS io)

    # The brick store (issue 21): conversion, reads, pyramid, budget, damage, BDV files.
    add_executable(store_tests io/StoreTest.cpp io/StreamTest.cpp io/StoreTestUtil.cpp io/IoTestUtil.cpp)
    target_link_libraries(store_tests PRIVATE diaphane_io_internal diaphane_test_support
                          GTest::gtest_main ZLIB::ZLIB diaphane_warnings)
    # One label: gtest_discover_tests flattens a list of labels ("io;cli" gives only io).
    gtest_discover_tests(store_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS store)
    if(TARGET diaphane-cli)
        add_executable(io_cli_tests io/CliIoTest.cpp io/DicomWriter.cpp io/IoTestUtil.cpp)
        target_link_libraries(io_cli_tests PRIVATE diaphane_io_internal diaphane_test_support
                              GTest::gtest_main nlohmann_json::nlohmann_json ZLIB::ZLIB
                              DCMTK::dcmdata diaphane_warnings)
        target_compile_definitions(io_cli_tests PRIVATE DIAPHANE_CLI="$<TARGET_FILE:diaphane-cli>")
        add_dependencies(io_cli_tests diaphane-cli)
        gtest_discover_tests(io_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "io;cli")

        add_executable(store_cli_tests io/StoreCliTest.cpp io/StoreTestUtil.cpp io/IoTestUtil.cpp)
        target_link_libraries(store_cli_tests PRIVATE diaphane_io_internal diaphane_test_support
                              GTest::gtest_main nlohmann_json::nlohmann_json ZLIB::ZLIB
                              diaphane_warnings)
        target_compile_definitions(store_cli_tests PRIVATE DIAPHANE_CLI="$<TARGET_FILE:diaphane-cli>")
        add_dependencies(store_cli_tests diaphane-cli)
        gtest_discover_tests(store_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS store)
        # Others read our stores: h5py (Debian's python3-h5py) and ParaView's pvpython through
        # the XDMF (skipped without it: scripts/setup.sh --with-paraview installs it).
        add_test(NAME store_h5py COMMAND /usr/bin/python3
                 ${CMAKE_CURRENT_SOURCE_DIR}/io/store_h5py_test.py --cli $<TARGET_FILE:diaphane-cli>)
        add_test(NAME store_paraview COMMAND bash
                 ${CMAKE_CURRENT_SOURCE_DIR}/io/run_pvpython_test.sh $<TARGET_FILE:diaphane-cli>)
        set_tests_properties(store_h5py store_paraview PROPERTIES
                             LABELS store SKIP_RETURN_CODE 77 TIMEOUT 300)
    endif()
endif()

# PACS networking (issue 22) against an Orthanc the tests start; see pacs/CMakeLists.txt.
if(TARGET diaphane_pacs)
    add_subdirectory(pacs)
endif()

# The Debian package, built with cpack from this build tree and run from a dpkg -x root.
add_subdirectory(packaging)

# libFuzzer targets for the readers (clang only; see fuzz/CMakeLists.txt).
option(DIAPHANE_FUZZ "Build the libFuzzer targets of the file readers (needs clang)" OFF)
if(DIAPHANE_FUZZ)
    add_subdirectory(fuzz)
endif()

# The desktop application (ui/): models without a window, the window under Xvfb (label gui).
if(TARGET diaphane_ui)
    add_subdirectory(ui)
endif()

# fluence_probe: the solved fluence on the benchmark's scenes against their cached references
# (issue 15). A measuring tool, not a test: see tests/probe/FluenceProbe.cpp.
if(TARGET diaphane_bench)
    add_executable(fluence_probe probe/FluenceProbe.cpp)
    target_link_libraries(fluence_probe PRIVATE diaphane_bench diaphane_test_support diaphane_core
                          diaphane_warnings)
    # caster_probe: our CPU ray caster against VTK's CPU mapper on the real scenes, interleaved
    # (issue 16's per-step gains). A measuring tool, not a test.
    add_executable(caster_probe probe/CasterProbe.cpp)
    target_link_libraries(caster_probe PRIVATE diaphane_bench diaphane_core diaphane_warnings)
    # load_probe: io::loadVolume against DCMTK's decode of the same files, alternated, with a
    # hash of each volume (issue 16's load goal). A measuring tool, not a test.
    add_executable(load_probe probe/LoadProbe.cpp)
    target_link_libraries(load_probe PRIVATE diaphane_bench diaphane_io diaphane_core
                          diaphane_warnings)
endif()
# solver_phases: the solved fluence's build time at 256^3 (coarse first level, fine, light change).
add_executable(solver_phases probe/SolverPhases.cpp)
target_link_libraries(solver_phases PRIVATE diaphane_core diaphane_warnings)
