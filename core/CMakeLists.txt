# diaphane_core: volume model, classification, CPU renderers. Standard library, GLM and libpng
# only: no Qt, OpenGL or VTK (tests/core_layering checks it).
add_library(diaphane_core STATIC
    src/AtomicFile.cpp
    src/AutoExposure.cpp
    src/BlockGrid.cpp
    src/BrickCache.cpp
    src/BrickedSampler.cpp
    src/Camera.cpp
    src/CellLayout.cpp
    src/Chandrasekhar.cpp
    src/Classification.cpp
    src/CoarseMedium.cpp
    src/CpuRayCaster.cpp
    src/CutMask.cpp
    src/DiffusionSolver.cpp
    src/DirectionSet.cpp
    src/DiscreteOrdinates.cpp
    src/FluenceGrid.cpp
    src/FluencePlan.cpp
    src/FluenceSolver.cpp
    src/GradientVolume.cpp
    src/Histogram.cpp
    src/Image.cpp
    src/IntensityProjection.cpp
    src/ImageMetrics.cpp
    src/LabelOptics.cpp
    src/Light.cpp
    src/LightVolume.cpp
    src/MajorantGrid.cpp
    src/Material.cpp
    src/Parallel.cpp
    src/PathTracer.cpp
    src/PreparedScene.cpp
    src/Phantoms.cpp
    src/PhotonTally.cpp
    src/ModalityInference.cpp
    src/Presets.cpp
    src/Project.cpp
    src/ProjectJsonReader.cpp
    src/ProjectScene.cpp
    src/ProjectSlices.cpp
    src/Measurements.cpp
    src/MaterialFromPoint.cpp
    src/Methods.cpp
    src/ScalarType.cpp
    src/Scene.cpp
    src/ShadowRay.cpp
    src/SliceColoring.cpp
    src/SliceFrame.cpp
    src/SliceGeometry.cpp
    src/SliceSampler.cpp
    src/SliceViewSettings.cpp
    src/StreamedVolume.cpp
    src/SurfacePick.cpp
    src/ScatterTemplate.cpp
    src/TemplateEstimator.cpp
    src/ToneCurve.cpp
    src/TemplateGenerator.cpp
    src/TemplateLibrary.cpp
    src/TransferFunction.cpp
    src/TransmittanceGrid.cpp
    src/TransmittanceSweep.cpp
    src/Volume.cpp
    src/VoxelAllocator.cpp
    src/VolumeAxes.cpp
    src/VolumeSampler.cpp
    src/WindowPresets.cpp
    src/WorkCounters.cpp
)
target_include_directories(diaphane_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# nlohmann_json (header-only) reads and writes project files; it stays out of core's headers.
find_package(nlohmann_json REQUIRED)
target_link_libraries(diaphane_core
    PUBLIC glm::glm Threads::Threads
    PRIVATE PNG::PNG nlohmann_json::nlohmann_json diaphane_warnings
)
target_link_libraries(diaphane_core PUBLIC diaphane_sanitizers)

# File readers (DCMTK, OpenJPEG) behind one interface; see io/CMakeLists.txt.
add_subdirectory(io)

# Movie export (FFmpeg) and the project's data loading through io/; see export/CMakeLists.txt.
add_subdirectory(export)

# DICOM networking with a PACS (DCMTK dcmnet) and the cache of retrieved series; see
# pacs/CMakeLists.txt.
add_subdirectory(pacs)
