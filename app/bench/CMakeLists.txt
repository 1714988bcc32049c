# diaphane_bench: `diaphane-cli bench`, speed against error (METHOD.md §8; issues 4, 6 and 10).
# VTK is used here and nowhere else: its ray casters are the peers timed in the same run, and its
# FreeType text renderer labels the plot. Without VTK the peer rows are skipped with the reason.
add_library(diaphane_bench STATIC
    src/BenchContext.cpp
    src/BenchOptions.cpp
    src/Benchmark.cpp
    src/BenchPlan.cpp
    src/BenchScenes.cpp
    src/Canvas.cpp
    src/DcmtkDecode.cpp
    src/FrameTiming.cpp
    src/GpuBench.cpp
    src/MachineInfo.cpp
    src/ParetoPlot.cpp
    src/ProcessMemory.cpp
    src/RealPlots.cpp
    src/RealReport.cpp
    src/RealRun.cpp
    src/RealScenes.cpp
    src/ReferenceCache.cpp
    src/ReportWriter.cpp
    src/ResultTable.cpp
    src/SceneRun.cpp
    src/VtkPeer.cpp
)
target_include_directories(diaphane_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(diaphane_bench PUBLIC diaphane_core PRIVATE diaphane_render diaphane_warnings)
get_filename_component(bench_default_data "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
target_compile_definitions(diaphane_bench PRIVATE
    DIAPHANE_BENCH_DEFAULT_DATA="${bench_default_data}")

# The LIDC CT scene needs the file readers (core/io); without them the bench runs the phantoms.
if(TARGET diaphane_io)
    target_link_libraries(diaphane_bench PRIVATE diaphane_io)
    target_compile_definitions(diaphane_bench PRIVATE DIAPHANE_BENCH_HAVE_IO=1)
endif()

# DCMTK's own decode of the real DICOM series: the peer of our loader's time (--real).
find_package(DCMTK QUIET CONFIG)
if(TARGET DCMTK::dcmdata)
    target_link_libraries(diaphane_bench PRIVATE DCMTK::dcmdata DCMTK::ofstd)
    target_compile_definitions(diaphane_bench PRIVATE DIAPHANE_BENCH_HAVE_DCMTK=1)
endif()

find_package(VTK 9 QUIET COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
             RenderingVolume RenderingVolumeOpenGL2 RenderingFreeType)
find_package(X11 QUIET)
if(VTK_FOUND AND X11_FOUND)
    target_link_libraries(diaphane_bench PRIVATE ${VTK_LIBRARIES} X11::X11)
    target_compile_definitions(diaphane_bench PRIVATE DIAPHANE_BENCH_HAVE_VTK=1)
    vtk_module_autoinit(TARGETS diaphane_bench MODULES ${VTK_LIBRARIES})
else()
    message(STATUS "diaphane_bench: VTK 9 or X11 not found; the VTK peer rows will be skipped")
endif()
