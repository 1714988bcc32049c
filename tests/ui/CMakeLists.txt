# ui_tests: the editor models without a window, and the application under Xvfb (label gui; run
# by scripts/test.sh under xvfb-run). GUI tests skip with the reason when there is no display.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(ui_tests
    UiTestMain.cpp
    UiTestSupport.cpp
    CameraControllerTest.cpp
    CropClipInteractorTest.cpp
    ViewportPolicyTest.cpp
    SceneDocumentTest.cpp
    TransferFunctionEditorModelTest.cpp
    AppTest.cpp
    LoadTest.cpp
    StallTest.cpp
    TypedInputTest.cpp
    ClippingPlaneTest.cpp
    OrientationControlsTest.cpp
    ProjectUnitsTest.cpp
    LayoutTest.cpp
    ScreenshotTest.cpp
    SliceViewsGuiTest.cpp
    PickScissorsGuiTest.cpp
    ../io/DicomWriter.cpp
    ConvertDialogTest.cpp
    EditLatencyTest.cpp
    WorkProgressTest.cpp
    LabelMapGuiTest.cpp
    ModalityProjectTest.cpp
)
set_target_properties(ui_tests PROPERTIES AUTOMOC ON)
find_package(DCMTK REQUIRED CONFIG)
target_include_directories(ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../io)
target_link_libraries(ui_tests PRIVATE diaphane_ui diaphane_test_support Qt6::Test GTest::gtest
                      DCMTK::dcmdata diaphane_warnings)
# One at a time: the GUI tests share the X server's keyboard focus, and a window activated by
# one test (ctest -j) takes the typed keys and shortcuts of another.
gtest_discover_tests(ui_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS gui TIMEOUT 600 RESOURCE_LOCK x-display
    DISCOVERY_EXTRA_ARGS --gtest_list_tests)
